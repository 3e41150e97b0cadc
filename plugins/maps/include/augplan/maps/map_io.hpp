// augplan maps — binary map files (TSDF + ESDF layers), marching-tetrahedra mesh export (PLY)
// and horizontal ESDF slice images (PNG).
//
// Map file format (little-endian), version 1:
//   char[8]  magic "AUGPMAP\0"
//   u32      version (1)
//   u32      voxels per block side (8)
//   f64      voxel size (m)
//   f32      truncation (m), f32 ESDF max distance (m), f32 min weight
//   u32      flags (bit 0: colour integrated)
//   u64      block count
//   per block: i32 x, y, z; u8 has_tsdf; u8 has_esdf;
//              [has_tsdf] 512 x (f32 distance, f32 weight, u8 b, g, r)
//              [has_esdf] 512 x f32 distance, 512 x u8 flags, 512 x u8 parent
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "augplan/maps/map_snapshot.hpp"

namespace augplan::maps {

/// Bad or truncated map file; what() names the file and the problem.
class MapFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint32_t kMapFileVersion = 1;

/// Serialises the map (atomically: temp file + rename). Throws std::runtime_error.
void save_map(const MapSnapshot& map, const std::filesystem::path& file);
std::string serialize_map(const MapSnapshot& map);
/// Throws MapFileError.
std::shared_ptr<const MapSnapshot> load_map(const std::filesystem::path& file);
/// The file's structure without loading it (header, every block record's size, no trailing
/// bytes): what validation checks before anything runs; voxel values are checked by load_map.
/// Throws MapFileError naming the file.
void check_map_file(const std::filesystem::path& file);
std::shared_ptr<const MapSnapshot> deserialize_map(const std::string& bytes, const std::string& name);

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;                 // world frame, m
  std::vector<std::array<std::uint8_t, 3>> colors;       // B, G, R per vertex (empty: no colour)
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Zero level set of the TSDF by marching tetrahedra (each voxel cube split into 6 tetrahedra
/// around its main diagonal, so no case table is needed and the surface is watertight).
/// Cubes with a corner weight below min_weight are skipped. Vertices are shared per edge.
TriangleMesh extract_mesh(const MapSnapshot& map, float min_weight = 0.0f);
/// Binary little-endian PLY, with vertex colours when the mesh has them. Atomic write.
void write_ply(const TriangleMesh& mesh, const std::filesystem::path& file);

struct SliceOptions {
  double height = 1.0;          // m, world z of the slice
  int pixels_per_voxel = 4;
  std::vector<std::vector<Eigen::Vector3d>> trajectories;  // drawn as polylines (x, y used)
};
/// A rendered slice: BGR bytes, row-major (3 per pixel, row 0 = largest y). Pixel (c, r) covers
/// world x in [x_min + c * metres_per_pixel, + metres_per_pixel), y in (y_max - (r + 1) * mpp, y_max - r * mpp].
struct SliceImage {
  int width = 0, height = 0;  // pixels
  std::vector<std::uint8_t> bgr;
  double x_min = 0, y_max = 0;  // m, world frame: the image's top-left corner
  double metres_per_pixel = 0;
};
/// ESDF slice as a BGR image: distance colour map (0 .. max_distance), unknown grey, occupied
/// (distance <= 0 or hallucinated obstacle) black. Image rows go from +y (top) to -y.
/// Throws std::runtime_error when the map is empty.
SliceImage render_slice(const MapSnapshot& map, const SliceOptions& options);
/// render_slice written as a PNG (atomically).
void write_slice_png(const MapSnapshot& map, const SliceOptions& options, const std::filesystem::path& file);

}  // namespace augplan::maps
