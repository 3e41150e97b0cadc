// Lambert shading of a scene's point lights (the simulated camera's, renderer.cpp).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "augplan/sim/scene.hpp"

namespace augplan::sim {

/// The scene's lights packed for shading, two per SSE2 instruction where the CPU has it. Per lane
/// the same IEEE operations in the same order as one light at a time, and the terms summed in
/// scene order, so the result has the bits of the plain loop (`irradiance_reference`, tests).
class LambertLights {
 public:
  explicit LambertLights(const Scene& scene) : ambient_(scene.ambient), n_(scene.lights.size()) {
    const std::size_t m = (n_ + 1) / 2 * 2;  // padded to pairs; the padding lane is never added
    for (auto* a : {&x_, &y_, &z_, &intensity_}) a->assign(m, 0.0);
    falloff_.assign(m, 1.0);
    for (std::size_t i = 0; i < n_; ++i) {
      const PointLight& l = scene.lights[i];
      x_[i] = l.position.x(), y_[i] = l.position.y(), z_[i] = l.position.z();
      intensity_[i] = l.intensity, falloff_[i] = l.falloff;
    }
  }

  /// ambient + the sum over lights of intensity cos / (1 + (d / falloff)^2) where cos > 0, at a
  /// world point p (m) with unit normal n; unclamped.
  double irradiance(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const {
    double I = ambient_;
#if defined(__SSE2__)
    const __m128d px = _mm_set1_pd(p.x()), py = _mm_set1_pd(p.y()), pz = _mm_set1_pd(p.z());
    const __m128d nx = _mm_set1_pd(n.x()), ny = _mm_set1_pd(n.y()), nz = _mm_set1_pd(n.z());
    const __m128d tiny = _mm_set1_pd(1e-9), one = _mm_set1_pd(1.0), zero = _mm_setzero_pd();
    for (std::size_t i = 0; i < n_; i += 2) {
      const __m128d lx = _mm_sub_pd(_mm_loadu_pd(&x_[i]), px), ly = _mm_sub_pd(_mm_loadu_pd(&y_[i]), py),
                    lz = _mm_sub_pd(_mm_loadu_pd(&z_[i]), pz);
      // Eigen's dot and squared norm of 3-vectors: (a0 b0 + a1 b1) + a2 b2.
      const __m128d n_dot_l = _mm_add_pd(_mm_add_pd(_mm_mul_pd(nx, lx), _mm_mul_pd(ny, ly)), _mm_mul_pd(nz, lz));
      // Both lights behind the surface: their cosines are <= 0 (the dot product's sign), they
      // add nothing; skip the square roots and divisions.
      if (_mm_movemask_pd(_mm_cmpgt_pd(n_dot_l, zero)) == 0) continue;
      const __m128d dist =
          _mm_sqrt_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(lx, lx), _mm_mul_pd(ly, ly)), _mm_mul_pd(lz, lz)));
      const __m128d c = _mm_div_pd(n_dot_l, _mm_max_pd(tiny, dist));  // std::max(dist, 1e-9), NaN kept
      const __m128d q = _mm_div_pd(dist, _mm_loadu_pd(&falloff_[i]));
      const __m128d term = _mm_div_pd(_mm_mul_pd(_mm_loadu_pd(&intensity_[i]), c), _mm_add_pd(one, _mm_mul_pd(q, q)));
      alignas(16) double t[2];
      _mm_store_pd(t, term);
      alignas(16) double cs[2];
      _mm_store_pd(cs, c);
      if (cs[0] > 0) I += t[0];
      if (i + 1 < n_ && cs[1] > 0) I += t[1];
    }
    return I;
#else
    return irradiance_reference(p, n);
#endif
  }

  /// The plain loop, one light at a time.
  double irradiance_reference(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const {
    double I = ambient_;
    for (std::size_t i = 0; i < n_; ++i) {
      const Eigen::Vector3d L = Eigen::Vector3d(x_[i], y_[i], z_[i]) - p;
      const double dist = L.norm();
      const double c = n.dot(L) / std::max(dist, 1e-9);
      if (c > 0) I += intensity_[i] * c / (1.0 + (dist / falloff_[i]) * (dist / falloff_[i]));
    }
    return I;
  }

 private:
  double ambient_;
  std::size_t n_;
  std::vector<double> x_, y_, z_, intensity_, falloff_;
};

}  // namespace augplan::sim
