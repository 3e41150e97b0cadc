// augplan maps — TSDF integration of depth images (projective) and point clouds (ray cast).
//
// Depth images: instead of casting a ray per pixel (voxblox "simple"/"merged"/"fast"), every
// voxel of every allocated block touched by the frame is projected into the image and updated
// from the nearest pixel (projective TSDF, as KinectFusion, Newcombe et al. 2011). Each voxel
// is visited exactly once per frame, the inner loop is a few multiply-adds plus one division,
// and no hash lookup happens per voxel. Blocks are found by marking, per pixel, the blocks of
// the truncation band around the measured point and, on a pixel grid coarse enough to still
// hit every block, the blocks crossed by the free-space (carving / clearing) part of the ray.
//
// Update (voxblox, Oleynikova et al. 2017, "const_weight = false", "use_weight_dropoff"):
//   sdf  = range(point) - range(voxel) along the viewing ray, clamped to <= truncation
//          (with incidence_correction, an in-band sdf times the cosine of the incidence angle:
//          on both sides of the surface, or only in front of it)
//   w    = max(1 / z_point^2, weight_floor) * confidence factor
//          (Laplace scale b: 1 / (1 + (b/b0)^2) in the band; in front of it, with
//          confidence_free_space, at least P(surface beyond the band) = 1 - exp(-margin/b) / 2)
//   w   *= (truncation + sdf) / (truncation - voxel_size)   when sdf < -voxel_size (drop-off)
//   D    = (D * W + sdf * w) / (W + w),  W = min(W + w, max_weight)
// Unlike voxblox the sdf is clamped before averaging, so one far free-space observation cannot
// drag a surface voxel by metres.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "incidence.hpp"
#include "mapper_impl.hpp"

namespace augplan::maps {
namespace {

struct UpdateParams {
  float trunc, inv_drop_den, drop_eps, max_weight;
};

inline bool update_voxel(TsdfVoxel& v, float sdf, float w, const UpdateParams& p) {
  if (sdf < -p.drop_eps) w *= std::max(0.0f, (p.trunc + sdf) * p.inv_drop_den);
  const float nw = v.weight + w;
  if (nw < 1e-7f) return false;
  v.distance = std::clamp((v.distance * v.weight + sdf * w) / nw, -p.trunc, p.trunc);
  v.weight = std::min(nw, p.max_weight);
  return true;
}

inline void blend_color(TsdfVoxel& v, float old_w, float w, const std::uint8_t* bgr) {
  const float a = w / (old_w + w);
  for (int c = 0; c < 3; ++c)
    v.color[c] = static_cast<std::uint8_t>(std::lround(v.color[c] + a * (float(bgr[c]) - v.color[c])));
}

/// Weight-averages Laplace scale b (m) into v.scale, with the weight v gained in this update
/// (v.weight - old_w; 0 at the weight cap, where the average stays).
inline void blend_scale(TsdfVoxel& v, float old_w, float b) {
  const float w = v.weight - old_w;
  if (!(w > 0.0f) || !(b >= 0.0f)) return;
  const float q = std::min(b / kTsdfScaleStep, 255.0f);
  const float mean = (float(v.scale) * old_w + q * w) / v.weight;
  v.scale = static_cast<std::uint8_t>(std::lround(std::clamp(mean, 0.0f, 255.0f)));
}

UpdateParams update_params(const MapperConfig& c) {
  UpdateParams p;
  p.trunc = static_cast<float>(c.truncation);
  p.drop_eps = c.use_weight_dropoff ? static_cast<float>(c.voxel_size) : 1e30f;
  p.inv_drop_den = c.use_weight_dropoff ? 1.0f / static_cast<float>(c.truncation - c.voxel_size) : 0.0f;
  p.max_weight = static_cast<float>(c.max_weight);
  return p;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void MapperConfig::validate() const {
  auto need = [](bool ok, const char* field, const char* what) {
    if (!ok) throw std::invalid_argument(std::string(field) + ": " + what);
  };
  need(voxel_size > 0, "voxel_size", "must be > 0");
  need(truncation > voxel_size, "truncation", "must be larger than voxel_size");
  need(max_ray_length > min_ray_length && min_ray_length >= 0, "max_ray_length",
       "must be larger than min_ray_length >= 0");
  need(max_weight > 0, "max_weight", "must be > 0");
  need(weight_floor >= 0, "weight_floor", "must be >= 0");
  need(esdf_max_distance > fixed_band(), "esdf_max_distance", "must be larger than the fixed band");
  need(esdf_uncertainty_scales >= 0 && std::isfinite(esdf_uncertainty_scales), "esdf_uncertainty_scales",
       "must be >= 0 and finite");
  need(confidence_b0 > 0, "confidence_b0", "must be > 0");
  need(min_weight > 0, "min_weight", "must be > 0");
  need(incidence_step >= 1, "incidence_step", "must be >= 1");
  need(incidence_min_cosine > 0 && incidence_min_cosine <= 1, "incidence_min_cosine", "must be in (0, 1]");
}

TsdfSlot* TsdfEsdfMapper::Impl::tsdf_slot(const BlockIndex& b, bool* allocated) {
  auto [it, inserted] = tsdf.try_emplace(b);
  if (inserted) {
    it->second = std::make_unique<TsdfSlot>();
    it->second->index = b;
    if (auto e = esdf.find(b); e != esdf.end()) {
      it->second->esdf = e->second.get();
      e->second->tsdf = it->second.get();
    }
  }
  if (allocated) *allocated = inserted;
  return it->second.get();
}

const double* TsdfEsdfMapper::Impl::PixelRays::get(int w, int h, double fx_, double fy_, double cx_, double cy_) {
  if (w == width && h == height && fx_ == fx && fy_ == fy && cx_ == cx && cy_ == cy) return rays.data();
  width = w, height = h, fx = fx_, fy = fy_, cx = cx_, cy = cy_;
  rays.resize(4 * static_cast<std::size_t>(w) * h);
  double* r = rays.data();
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u, r += 4) {
      const Eigen::Vector3d ray_c((u - cx) / fx, (v - cy) / fy, 1.0);
      const double len = ray_c.norm();
      const Eigen::Vector3d unit = ray_c / len;
      r[0] = unit.x(), r[1] = unit.y(), r[2] = unit.z(), r[3] = len;
    }
  return rays.data();
}

IntegrationStats TsdfEsdfMapper::integrate_depth(const DepthFrame& f) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  const MapperConfig& c = config_;
  IntegrationStats st;
  if (!f.depth || f.width <= 0 || f.height <= 0 || !(f.fx > 0) || !(f.fy > 0))
    throw std::invalid_argument("integrate_depth: empty depth image or bad intrinsics");
  const int W = f.width, H = f.height;
  const double bs = c.voxel_size * kVoxelsPerSide, inv_bs = 1.0 / bs;
  const double trunc = c.truncation;
  const double clear_range = c.clearing_distance > 0 ? c.clearing_distance : 0.0;
  const double reach = std::max(c.max_ray_length, clear_range) + trunc;
  const Eigen::Vector3d o = f.T_world_camera.translation();
  const Eigen::Matrix3d R_wc = f.T_world_camera.linear();

  // --- 1. mark the blocks of this frame in a dense grid around the camera ---
  const BlockIndex bmin{grid_floor(o.x() - reach, inv_bs), grid_floor(o.y() - reach, inv_bs),
                        grid_floor(o.z() - reach, inv_bs)};
  const int nx = grid_floor(o.x() + reach, inv_bs) - bmin.x + 1;
  const int ny = grid_floor(o.y() + reach, inv_bs) - bmin.y + 1;
  const int nz = grid_floor(o.z() + reach, inv_bs) - bmin.z + 1;
  m.mark.assign(static_cast<std::size_t>(nx) * ny * nz, 0);
  auto mark_cell = [&](int bx, int by, int bz) {
    const int x = bx - bmin.x, y = by - bmin.y, z = bz - bmin.z;
    if (x >= 0 && y >= 0 && z >= 0 && x < nx && y < ny && z < nz)
      m.mark[(static_cast<std::size_t>(z) * ny + y) * nx + x] = 1;
    return true;
  };
  // Neighbouring pixels' band points mostly fall in the block of the previous pixel's point of
  // the same kind: a coordinate inside that block's [floor, floor + 1) has that floor, and a
  // block marked once this frame needs no second mark.
  struct LastBlock {
    double floor[3] = {std::nan(""), std::nan(""), std::nan("")};  // NaN: nothing marked yet
  };
  LastBlock last_band[3];  // front edge, surface, back edge of the truncation band
  auto mark_point = [&](const Eigen::Vector3d& p, LastBlock& last) {
    bool same = true;
    for (int k = 0; k < 3; ++k) {
      const double g = p[k] * inv_bs;  // as grid_floor(p[k], inv_bs)
      if (g >= last.floor[k] && g < last.floor[k] + 1.0) continue;
      last.floor[k] = floor_to_int(g);
      same = false;
    }
    if (!same) mark_cell(static_cast<int>(last.floor[0]), static_cast<int>(last.floor[1]), static_cast<int>(last.floor[2]));
  };
  // Coarse pixel grid for the free-space rays: neighbouring rays stay < half a block apart.
  const int stride = std::max(1, static_cast<int>(std::min(f.fx, f.fy) * bs / (2.0 * reach)));
  const double* rays = m.pixel_rays.get(W, H, f.fx, f.fy, f.cx, f.cy);
  for (int v = 0; v < H; ++v) {
    const float* row = f.depth + static_cast<std::size_t>(v) * W;
    const bool coarse_row = (v % stride == 0) || v == H - 1;
    for (int u = 0; u < W; ++u) {
      const double d = row[u];
      const bool coarse = coarse_row && ((u % stride == 0) || u == W - 1);
      const bool valid = d > 0 && std::isfinite(d);
      if (!valid && !(coarse && c.clear_invalid && clear_range > 0)) continue;
      const double* ray = rays + 4 * (static_cast<std::size_t>(v) * W + u);
      const double len = ray[3];
      const Eigen::Vector3d dir = R_wc * Eigen::Vector3d(ray[0], ray[1], ray[2]);
      const double r = valid ? d * len : 0.0;
      if (valid && r >= c.min_ray_length && r <= c.max_ray_length) {
        mark_point(o + dir * (r - trunc), last_band[0]);
        mark_point(o + dir * r, last_band[1]);
        mark_point(o + dir * (r + trunc), last_band[2]);
        if (coarse && c.carving) traverse_cells(o, o + dir * r, inv_bs, mark_cell);
      } else if (coarse && clear_range > 0 && (valid ? r > c.max_ray_length : c.clear_invalid)) {
        traverse_cells(o, o + dir * (valid ? std::min(r, clear_range) : clear_range), inv_bs, mark_cell);
      }
    }
  }

  // --- 2. look up / allocate the marked blocks ---
  m.band.clear();
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        if (!m.mark[(static_cast<std::size_t>(z) * ny + y) * nx + x]) continue;
        bool allocated = false;
        m.band.push_back(m.tsdf_slot({bmin.x + x, bmin.y + y, bmin.z + z}, &allocated));
        st.blocks_allocated += allocated;
      }
  st.blocks_in_band = m.band.size();

  // --- 3. projective update of every voxel of those blocks ---
  const Eigen::Isometry3d T_cw = f.T_world_camera.inverse();
  const Eigen::Matrix3f R = T_cw.linear().cast<float>();
  const Eigen::Vector3f t = T_cw.translation().cast<float>();
  const float vs = static_cast<float>(c.voxel_size);
  const float fx = static_cast<float>(f.fx), fy = static_cast<float>(f.fy);
  const float cx = static_cast<float>(f.cx), cy = static_cast<float>(f.cy);
  const float umax = W - 0.5f, vmax = H - 0.5f;
  const float ftrunc = static_cast<float>(trunc);
  const float min_ray = static_cast<float>(c.min_ray_length), max_ray = static_cast<float>(c.max_ray_length);
  const float fclear = static_cast<float>(clear_range);
  const float floor_w = static_cast<float>(c.weight_floor);
  const float clear_w = clear_range > 0 ? std::max(1.0f / (fclear * fclear), floor_w) : 0.0f;
  const bool use_conf = f.confidence && c.confidence_mode == ConfidenceMode::ScaleWeight &&
                        f.confidence_kind != DepthFrame::ConfidenceKind::None;
  const bool laplace = f.confidence_kind == DepthFrame::ConfidenceKind::LaplaceScale;
  const float inv_b0 = static_cast<float>(1.0 / c.confidence_b0);
  const bool free_space_conf = c.confidence_free_space;
  // Each voxel's in-band updates average their Laplace scale into TsdfVoxel::scale (for the
  // ESDF's uncertainty offset and MapQuery::surface_scale); nothing else reads the byte.
  const bool keep_scale = laplace && f.confidence;
  const bool carving = c.carving, clear_invalid = c.clear_invalid && clear_range > 0;
  const UpdateParams up = update_params(c);
  const float* incidence = nullptr;
  const bool incidence_behind = c.incidence_correction == IncidenceCorrection::Both;
  if (c.incidence_correction != IncidenceCorrection::Off) {
    IncidenceOptions io;
    io.step = c.incidence_step;
    io.min_cosine = static_cast<float>(c.incidence_min_cosine);
    incidence_cosines(f.depth, W, H, f.fx, f.fy, f.cx, f.cy, io, m.incidence);
    incidence = m.incidence.data();
  }
  const float block_radius = static_cast<float>(bs * 0.8660254);
  if (f.bgr) m.has_color = true;

  for (TsdfSlot* slot : m.band) {
    const Eigen::Vector3f ob = Eigen::Vector3f(slot->index.x, slot->index.y, slot->index.z) * static_cast<float>(bs);
    const Eigen::Vector3f centre = R * (ob + Eigen::Vector3f::Constant(static_cast<float>(bs) * 0.5f)) + t;
    if (centre.z() < -block_radius) continue;  // entirely behind the camera
    const Eigen::Vector3f p0 = R * (ob + Eigen::Vector3f::Constant(vs * 0.5f)) + t;
    const Eigen::Vector3f ax = R.col(0) * vs, ay = R.col(1) * vs, az = R.col(2) * vs;
    TsdfBlock* blk = nullptr;
    std::size_t updated = 0;
    for (int z = 0; z < kVoxelsPerSide; ++z) {
      for (int y = 0; y < kVoxelsPerSide; ++y) {
        const Eigen::Vector3f base = p0 + ay * float(y) + az * float(z);
        for (int x = 0; x < kVoxelsPerSide; ++x) {
          const Eigen::Vector3f p = base + ax * float(x);
          if (p.z() <= 1e-4f) continue;
          const float inv_z = 1.0f / p.z();
          const float u = fx * p.x() * inv_z + cx, v = fy * p.y() * inv_z + cy;
          if (!(u > -0.5f && u < umax && v > -0.5f && v < vmax)) continue;
          const int pix = static_cast<int>(v + 0.5f) * W + static_cast<int>(u + 0.5f);
          const float d = f.depth[pix];
          const float range_v = p.norm();
          const float scale = range_v * inv_z;  // ray length per unit of z
          float sdf, w;
          float free_margin = 0.0f;  // ray length between the band's front edge and this voxel (m)
          if (d > 0 && std::isfinite(d)) {
            const float r = d * scale;
            if (r >= min_ray && r <= max_ray) {
              sdf = r - range_v;
              if (sdf < -ftrunc) continue;
              if (sdf > ftrunc) {
                if (!carving) continue;
                free_margin = sdf - ftrunc;
                sdf = ftrunc;
              } else if (incidence && (sdf > 0 || incidence_behind)) {
                sdf *= incidence[pix];
              }
              w = std::max(1.0f / (d * d), floor_w);
            } else if (r > max_ray && fclear > 0 && range_v <= std::min(r, fclear)) {
              sdf = ftrunc;
              w = clear_w;
            } else {
              continue;
            }
          } else if (clear_invalid && range_v <= fclear) {
            sdf = ftrunc;
            w = clear_w;
          } else {
            continue;
          }
          if (use_conf) {
            const float q = f.confidence[pix];
            float k;
            if (laplace) {
              k = 0.0f;
              if (q >= 0 && std::isfinite(q)) {
                const float b = q * inv_b0;
                k = 1.0f / (1.0f + b * b);
                if (free_space_conf && free_margin > 0 && q > 0)
                  k = std::max(k, 1.0f - 0.5f * std::exp(-free_margin / (q * scale)));  // b along the ray
              }
            } else {
              k = std::isfinite(q) ? std::clamp(q, 0.0f, 1.0f) : 0.0f;
            }
            w *= k;
          }
          if (!blk) blk = &slot->block.write();
          TsdfVoxel& vox = blk->voxels[local_index(x, y, z)];
          const float old_w = vox.weight;
          if (update_voxel(vox, sdf, w, up)) {
            ++updated;
            const bool in_band = sdf < ftrunc && sdf > -ftrunc;
            if (f.bgr && in_band) blend_color(vox, old_w, vox.weight - old_w, f.bgr + 3 * pix);
            if (keep_scale && in_band) blend_scale(vox, old_w, f.confidence[pix]);
          }
        }
      }
    }
    if (updated) {
      m.mark_dirty(slot);
      st.voxels_updated += updated;
    }
  }
  st.ms = ms_since(t0);
  return st;
}

IntegrationStats TsdfEsdfMapper::integrate_points(const std::vector<Eigen::Vector3f>& pts,
                                                  const std::vector<std::array<std::uint8_t, 3>>& colors,
                                                  const Eigen::Isometry3d& T_ws) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  const MapperConfig& c = config_;
  IntegrationStats st;
  const bool has_color = !colors.empty() && colors.size() == pts.size();
  if (has_color) m.has_color = true;
  const double vs = c.voxel_size, inv_vs = 1.0 / vs;
  const double trunc = c.truncation;
  const UpdateParams up = update_params(c);
  const Eigen::Vector3d o = T_ws.translation();
  const double clear_range = c.clearing_distance > 0 ? c.clearing_distance : 0.0;
  TsdfSlot* last = nullptr;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d ps = pts[i].cast<double>();
    const double r = ps.norm();
    if (!(r >= c.min_ray_length) || !std::isfinite(r)) continue;
    const bool clearing = r > c.max_ray_length;
    if (clearing && clear_range <= 0) continue;
    const Eigen::Vector3d dir = T_ws.linear() * (ps / r);
    const double r_end = clearing ? std::min(r, clear_range) : r + trunc;
    const double r_start = (clearing || c.carving) ? 0.0 : std::max(0.0, r - trunc);
    // Range weight: the sensor frame of a lidar has no optical axis, so 1 / range^2.
    const float w = static_cast<float>(std::max(1.0 / ((clearing ? clear_range : r) * (clearing ? clear_range : r)), c.weight_floor));
    traverse_cells(o + dir * r_start, o + dir * r_end, inv_vs, [&](int ix, int iy, int iz) {
      const BlockIndex b{block_of(ix), block_of(iy), block_of(iz)};
      if (!last || !(last->index == b)) {
        bool allocated = false;
        last = m.tsdf_slot(b, &allocated);
        st.blocks_allocated += allocated;
      }
      const Eigen::Vector3d centre = (Eigen::Vector3d(ix, iy, iz) + Eigen::Vector3d::Constant(0.5)) * vs;
      float sdf = clearing ? static_cast<float>(trunc) : static_cast<float>(r - (centre - o).dot(dir));
      if (sdf < -trunc) return true;
      sdf = std::min(sdf, static_cast<float>(trunc));
      TsdfVoxel& vox = last->block.write().voxels[local_index(local_of(ix), local_of(iy), local_of(iz))];
      const float old_w = vox.weight;
      if (update_voxel(vox, sdf, w, up)) {
        ++st.voxels_updated;
        m.mark_dirty(last);
        if (has_color && std::abs(sdf) < trunc) blend_color(vox, old_w, vox.weight - old_w, colors[i].data());
      }
      return true;
    });
  }
  st.blocks_in_band = m.dirty.size();
  st.ms = ms_since(t0);
  return st;
}

}  // namespace augplan::maps
