#include "augplan/maps_octomap/depth_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace augplan::maps_octomap {

std::vector<Eigen::Vector3f> depth_to_world_points(const Image<float>& depth, const CameraInfo& info,
                                                   const Eigen::Isometry3d& T_world_camera, int stride) {
  if (depth.width() != info.width || depth.height() != info.height)
    throw std::invalid_argument("depth image is " + std::to_string(depth.width()) + "x" +
                                std::to_string(depth.height()) + " but the camera info says " +
                                std::to_string(info.width) + "x" + std::to_string(info.height));
  if (!(info.fx > 0) || !(info.fy > 0))
    throw std::invalid_argument("camera info has non-positive focal length");
  stride = std::max(1, stride);
  // Per-column and per-row ray slopes, so that the inner loop is one multiply-add per axis.
  std::vector<double> sx(depth.width()), sy(depth.height());
  for (int u = 0; u < depth.width(); ++u) sx[u] = (u - info.cx) / info.fx;
  for (int v = 0; v < depth.height(); ++v) sy[v] = (v - info.cy) / info.fy;
  const Eigen::Matrix3d R = T_world_camera.linear();
  const Eigen::Vector3d t = T_world_camera.translation();
  std::vector<Eigen::Vector3f> out;
  out.reserve(depth.size() / (stride * stride));
  for (int v = 0; v < depth.height(); v += stride) {
    const float* row = depth.row(v);
    for (int u = 0; u < depth.width(); u += stride) {
      const float z = row[u * depth.channels()];
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      const Eigen::Vector3d p_c(sx[u] * z, sy[v] * z, z);
      out.push_back((R * p_c + t).cast<float>());
    }
  }
  return out;
}

std::vector<float> depth_hit_weights(const Image<float>& depth, const Image<float>& confidence,
                                     const std::string& confidence_kind, double b0, int stride) {
  if (confidence.width() != depth.width() || confidence.height() != depth.height())
    throw std::invalid_argument("confidence image is " + std::to_string(confidence.width()) + "x" +
                                std::to_string(confidence.height()) + " but the depth image is " +
                                std::to_string(depth.width()) + "x" + std::to_string(depth.height()));
  const bool laplace = confidence_kind == "laplace_scale";
  if (!laplace && confidence_kind != "weight")
    throw std::invalid_argument("confidence kind '" + confidence_kind + "': expected laplace_scale or weight");
  if (!(b0 > 0)) throw std::invalid_argument("confidence b0 must be positive");
  stride = std::max(1, stride);
  const float inv_b0 = static_cast<float>(1.0 / b0);
  std::vector<float> out;
  out.reserve(depth.size() / (stride * stride));
  // The same pixels as depth_to_world_points, in its order.
  for (int v = 0; v < depth.height(); v += stride) {
    const float* row = depth.row(v);
    const float* conf = confidence.row(v);
    for (int u = 0; u < depth.width(); u += stride) {
      const float z = row[u * depth.channels()];
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      const float q = conf[u * confidence.channels()];
      float w = 0.0f;
      if (std::isfinite(q) && q >= 0.0f) {
        if (laplace) {
          const float b = q * inv_b0;
          w = 1.0f / (1.0f + b * b);
        } else {
          w = std::min(q, 1.0f);
        }
      }
      out.push_back(w);
    }
  }
  return out;
}

}  // namespace augplan::maps_octomap
