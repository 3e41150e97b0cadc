// augplan maps — MapSnapshot: MapQuery over shared immutable TSDF/ESDF blocks.
#include "augplan/maps/map_snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mapper_impl.hpp"

namespace augplan::maps {

MapSnapshot::MapSnapshot(MapInfo info, BlockMap blocks)
    : info_(info), inv_voxel_(1.0 / info.voxel_size), blocks_(std::move(blocks)) {
  const double bs = info_.block_size();
  if (blocks_.empty()) return;
  BlockIndex lo = blocks_.begin()->first, hi = lo;
  for (const auto& [b, pair] : blocks_) {
    bounds_.extend(Eigen::Vector3d(b.x, b.y, b.z) * bs);
    bounds_.extend(Eigen::Vector3d(b.x + 1, b.y + 1, b.z + 1) * bs);
    lo = {std::min(lo.x, b.x), std::min(lo.y, b.y), std::min(lo.z, b.z)};
    hi = {std::max(hi.x, b.x), std::max(hi.y, b.y), std::max(hi.z, b.z)};
  }
  if (dense_.reset({lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z}, blocks_.size()))
    for (const auto& [b, pair] : blocks_) dense_.set(b.x, b.y, b.z, &pair);
}

const BlockPair* MapSnapshot::find(int bx, int by, int bz) const {
  if (!dense_.empty()) return dense_.find(bx, by, bz);
  auto it = blocks_.find({bx, by, bz});
  return it == blocks_.end() ? nullptr : &it->second;
}

const TsdfVoxel* MapSnapshot::tsdf_voxel(int x, int y, int z) const {
  const BlockPair* p = find(block_of(x), block_of(y), block_of(z));
  if (!p || !p->tsdf) return nullptr;
  return &p->tsdf->voxels[local_index(local_of(x), local_of(y), local_of(z))];
}

std::uint8_t MapSnapshot::esdf_flags(int x, int y, int z) const {
  const BlockPair* p = find(block_of(x), block_of(y), block_of(z));
  if (!p || !p->esdf) return 0;
  return p->esdf->flags[local_index(local_of(x), local_of(y), local_of(z))];
}

std::optional<float> MapSnapshot::esdf_value(int x, int y, int z) const {
  const BlockPair* p = find(block_of(x), block_of(y), block_of(z));
  if (!p || !p->esdf) return std::nullopt;
  const int i = local_index(local_of(x), local_of(y), local_of(z));
  if (!(p->esdf->flags[i] & kEsdfObserved)) return std::nullopt;
  return p->esdf->distance[i];
}

VoxelState MapSnapshot::voxel_state(int x, int y, int z) const {
  const BlockPair* p = find(block_of(x), block_of(y), block_of(z));
  if (!p) return VoxelState::Unknown;
  const int i = local_index(local_of(x), local_of(y), local_of(z));
  if (p->tsdf) {
    const TsdfVoxel& v = p->tsdf->voxels[i];
    if (v.weight >= info_.min_weight) return v.distance <= 0 ? VoxelState::Occupied : VoxelState::Free;
  }
  if (p->esdf && (p->esdf->flags[i] & kEsdfHallucinated))
    return (p->esdf->flags[i] & kEsdfFixed) ? VoxelState::Occupied : VoxelState::Free;
  return VoxelState::Unknown;
}

VoxelState MapSnapshot::state(const Eigen::Vector3d& p) const {
  const double inv = inv_voxel_;
  return voxel_state(grid_floor(p.x(), inv), grid_floor(p.y(), inv), grid_floor(p.z(), inv));
}

VoxelState MapSnapshot::observed_state(const Eigen::Vector3d& p) const {
  const double inv = inv_voxel_;
  const TsdfVoxel* v = tsdf_voxel(grid_floor(p.x(), inv), grid_floor(p.y(), inv), grid_floor(p.z(), inv));
  if (!v || v->weight < info_.min_weight) return VoxelState::Unknown;
  return v->distance <= 0 ? VoxelState::Occupied : VoxelState::Free;
}

const TsdfVoxel* MapSnapshot::band_voxel(int x, int y, int z) const {
  const TsdfVoxel* v = tsdf_voxel(x, y, z);
  return v && v->weight >= info_.min_weight && std::abs(v->distance) < info_.truncation ? v : nullptr;
}

std::optional<double> MapSnapshot::surface_distance(const Eigen::Vector3d& p) const {
  const double inv = inv_voxel_;
  const int x = grid_floor(p.x(), inv), y = grid_floor(p.y(), inv), z = grid_floor(p.z(), inv);
  if (const TsdfVoxel* v = band_voxel(x, y, z)) return v->distance;
  if (const auto e = esdf_value(x, y, z)) return *e;
  return std::nullopt;
}

std::optional<double> MapSnapshot::surface_scale(const Eigen::Vector3d& p) const {
  const double inv = inv_voxel_;
  const TsdfVoxel* v = band_voxel(grid_floor(p.x(), inv), grid_floor(p.y(), inv), grid_floor(p.z(), inv));
  if (!v) return std::nullopt;
  return double(v->scale) * double(kTsdfScaleStep);
}

std::optional<DistanceSample> MapSnapshot::distance(const Eigen::Vector3d& p) const {
  const double inv = inv_voxel_;
  const Eigen::Vector3d g = p * inv - Eigen::Vector3d::Constant(0.5);  // voxel-centre grid
  const int x0 = static_cast<int>(std::floor(g.x())), y0 = static_cast<int>(std::floor(g.y())),
            z0 = static_cast<int>(std::floor(g.z()));
  const Eigen::Vector3d f = g - Eigen::Vector3d(x0, y0, z0);
  double c[8];
  bool all = true;
  // The eight corners mostly share a block: it is looked up again only when a corner leaves it.
  const BlockPair* block = nullptr;
  BlockIndex at{0, 0, 0};
  for (int k = 0; k < 8; ++k) {
    const int x = x0 + (k & 1), y = y0 + ((k >> 1) & 1), z = z0 + ((k >> 2) & 1);
    const BlockIndex b{block_of(x), block_of(y), block_of(z)};
    if (k == 0 || !(b == at)) block = find(b.x, b.y, b.z), at = b;
    const int i = local_index(local_of(x), local_of(y), local_of(z));
    if (!block || !block->esdf || !(block->esdf->flags[i] & kEsdfObserved)) {
      all = false;
      break;
    }
    c[k] = block->esdf->distance[i];
  }
  DistanceSample s;
  if (!all) {
    const auto v = esdf_value(grid_floor(p.x(), inv), grid_floor(p.y(), inv), grid_floor(p.z(), inv));
    if (!v) return std::nullopt;
    s.distance = *v;
    return s;
  }
  // Trilinear interpolation and its analytic derivative.
  const double fx = f.x(), fy = f.y(), fz = f.z();
  auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
  const double c00 = lerp(c[0], c[1], fx), c10 = lerp(c[2], c[3], fx);
  const double c01 = lerp(c[4], c[5], fx), c11 = lerp(c[6], c[7], fx);
  const double c0 = lerp(c00, c10, fy), c1 = lerp(c01, c11, fy);
  s.distance = lerp(c0, c1, fz);
  const double dx0 = lerp(c[1] - c[0], c[3] - c[2], fy), dx1 = lerp(c[5] - c[4], c[7] - c[6], fy);
  const double gx = lerp(dx0, dx1, fz);
  const double gy = lerp(c10 - c00, c11 - c01, fz);
  const double gz = c1 - c0;
  s.gradient = Eigen::Vector3d(gx, gy, gz) * inv;
  const double n = s.gradient.norm();
  s.gradient = n > 1e-9 ? Eigen::Vector3d(s.gradient / n) : Eigen::Vector3d::Zero();
  return s;
}

std::optional<Eigen::Vector3d> MapSnapshot::raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                                    double max_range, bool unknown_blocks) const {
  const double n = direction.norm();
  if (!(n > 0) || !(max_range > 0)) return std::nullopt;
  const Eigen::Vector3d dir = direction / n;
  const double inv = inv_voxel_;
  std::optional<Eigen::Vector3d> hit;
  const Eigen::Vector3d end = origin + dir * max_range;
  traverse_cells(origin, end, inv, [&](int x, int y, int z) {
    const VoxelState s = voxel_state(x, y, z);
    if (s == VoxelState::Occupied || (unknown_blocks && s == VoxelState::Unknown)) {
      // Entry point of the ray into this voxel's cube (slab test); origin when inside.
      const Eigen::Vector3d lo = Eigen::Vector3d(x, y, z) * info_.voxel_size;
      const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(info_.voxel_size);
      double t0 = 0.0;
      for (int k = 0; k < 3; ++k) {
        if (std::abs(dir[k]) < 1e-12) continue;
        const double ta = (lo[k] - origin[k]) / dir[k], tb = (hi[k] - origin[k]) / dir[k];
        t0 = std::max(t0, std::min(ta, tb));
      }
      hit = origin + dir * std::min(t0, max_range);
      return false;
    }
    return true;
  });
  return hit;
}

}  // namespace augplan::maps
