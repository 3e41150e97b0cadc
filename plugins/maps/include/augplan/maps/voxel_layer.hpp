// augplan maps — voxel and block types of the block-hashed TSDF/ESDF map.
//
// Layout follows voxblox (Oleynikova et al., IROS 2017): the world is cut into cubic blocks of
// kVoxelsPerSide^3 voxels, allocated on demand and found through a hash map keyed by the
// integer block index. Block (i, j, k) covers [i, i+1) * block_size along x (etc.); voxel
// (x, y, z) of a block has its centre at block_origin + (x + 0.5) * voxel_size.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace augplan::maps {

inline constexpr int kVoxelsPerSide = 8;
inline constexpr int kVoxelsPerBlock = kVoxelsPerSide * kVoxelsPerSide * kVoxelsPerSide;

/// Local voxel index inside a block: x + 8 * (y + 8 * z).
constexpr int local_index(int x, int y, int z) { return x + kVoxelsPerSide * (y + kVoxelsPerSide * z); }

struct BlockIndex {
  int x = 0, y = 0, z = 0;
  bool operator==(const BlockIndex&) const = default;
};

struct BlockIndexHash {
  std::size_t operator()(const BlockIndex& b) const noexcept {
    // Large primes (Teschner et al. 2003, "Optimized spatial hashing").
    return static_cast<std::size_t>(static_cast<std::uint32_t>(b.x) * 73856093u ^
                                    static_cast<std::uint32_t>(b.y) * 19349669u ^
                                    static_cast<std::uint32_t>(b.z) * 83492791u);
  }
};

/// static_cast<int>(std::floor(x)) for every x whose floor is in int's range, by truncation and
/// a correction: about half floor()'s cost on baseline x86-64, which has no floor instruction
/// (it is the inner loop of marking a depth frame's blocks).
inline int floor_to_int(double x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<double>(i));
}
/// Integer index of the voxel containing coordinate `c` (m) on a grid of pitch `voxel_size`.
inline int grid_floor(double c, double inv_size) { return floor_to_int(c * inv_size); }
/// Block index of a global voxel index (floor division by kVoxelsPerSide).
inline int block_of(int voxel) { return voxel >= 0 ? voxel / kVoxelsPerSide : -((-voxel - 1) / kVoxelsPerSide) - 1; }
inline int local_of(int voxel) { return voxel - block_of(voxel) * kVoxelsPerSide; }

/// One TSDF voxel: 12 bytes like voxblox. distance (m, truncated, positive in front of the
/// surface), weight (sum of integration weights, 0 = never observed), colour (B, G, R), and
/// scale: the weight-averaged Laplace scale of the in-band updates in steps of
/// kTsdfScaleStep (saturating at 255 steps); kept for depth with Laplace-scale confidence, else
/// 0 (read by MapQuery::surface_scale and MapperConfig::esdf_uncertainty_scales). Not saved in map
/// files.
struct TsdfVoxel {
  float distance = 0.0f;
  float weight = 0.0f;
  std::uint8_t color[3] = {0, 0, 0};
  std::uint8_t scale = 0;
};
static_assert(sizeof(TsdfVoxel) == 12, "TSDF voxel must stay 12 bytes");
inline constexpr float kTsdfScaleStep = 0.002f;  // m per step of TsdfVoxel::scale (0 - 0.51 m)

struct TsdfBlock {
  std::array<TsdfVoxel, kVoxelsPerBlock> voxels{};
};

/// ESDF voxel flags.
enum EsdfFlag : std::uint8_t {
  kEsdfObserved = 1,      // has a distance (observed in the TSDF, or hallucinated)
  kEsdfFixed = 2,         // in the fixed band near the surface: distance = TSDF distance
  kEsdfInside = 4,        // behind the surface (negative side)
  kEsdfHallucinated = 8,  // unknown voxel turned into an obstacle (or free) by a robot sphere
  kEsdfQueued = 16,       // in the update queue (working state only)
};
inline constexpr std::uint8_t kNoParent = 255;

/// ESDF block: structure of arrays (distance is touched most, keep it dense).
/// parent: direction code 0..26 (dx+1 + 3 (dy+1) + 9 (dz+1)) of the neighbour this voxel's
/// distance was propagated from, kNoParent for sources and unreached voxels.
struct EsdfBlock {
  std::array<float, kVoxelsPerBlock> distance{};
  std::array<std::uint8_t, kVoxelsPerBlock> flags{};
  std::array<std::uint8_t, kVoxelsPerBlock> parent{};
  EsdfBlock() { parent.fill(kNoParent); }
};

}  // namespace augplan::maps
