// augplan sim — reading triangle meshes (Wavefront OBJ; PLY ascii and binary little-endian).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "augplan/sim/scene.hpp"

namespace augplan::sim {

/// A mesh file that cannot be read; what() starts with "<file>:" (and the line for text
/// formats) and says what was expected.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// OBJ: `v x y z` and `f a b c ...` (polygons are fan-triangulated; `a/b/c` and negative
/// indices allowed; other records ignored). PLY: format ascii 1.0 or binary_little_endian 1.0,
/// element vertex with float/double x, y, z (other properties skipped), element face with a
/// list of vertex indices. Units are taken as metres; every vertex must be finite and within
/// kMaxCoordinate (augplan/input_checks.hpp). Throws MeshError.
TriangleMesh load_mesh(const std::filesystem::path& file);
TriangleMesh load_obj(const std::filesystem::path& file);
TriangleMesh load_ply(const std::filesystem::path& file);

/// Applies `T` to every vertex of `mesh` (a mesh read from `file`), in double precision, and
/// checks each result as load_mesh checks vertices. `what` names the transform in the error
/// ("after mesh_scale 10"). Throws MeshError naming the file and the vertex (0-based).
void transform_mesh(TriangleMesh& mesh, const Eigen::Affine3d& T, const std::filesystem::path& file,
                    const std::string& what);

}  // namespace augplan::sim
