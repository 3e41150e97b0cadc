// augplan maps — how obliquely each pixel's ray meets the surface it hit, from the depth image.
//
// A projective TSDF (tsdf_integration.cpp) measures distance along the viewing ray: a voxel at
// perpendicular distance s from a wall seen at incidence angle a gets s / cos a. On walls seen
// at grazing angles (a corridor's side walls) that overstates the free space next to them by a
// factor 2-5, and an ESDF seeded from those values tells the planner it has centimetres it does
// not have. Scaling the in-band distance by cos a gives the distance to the surface's tangent
// plane instead (the point-to-plane distance of Chen & Medioni 1992 / KinectFusion's ICP).
#pragma once

#include <vector>

namespace augplan::maps {

struct IncidenceOptions {
  int step = 2;             // px, half-width of the difference stencil
  float min_cosine = 0.2f;  // cos a is clamped to [min_cosine, 1] (a <= 78 deg)
  /// A neighbour farther than this share of the depth per pixel of step is across a depth edge
  /// and not used (one-sided differences there); 5 % per pixel accepts planes up to ~85 deg at
  /// a 69 deg field of view over 320 px.
  float edge_per_px = 0.05f;
};

/// out[v * width + u] = |cos| of the angle between the ray of pixel (u, v) and the normal of
/// the surface there, from central (or, at depth edges, one-sided) differences of the
/// back-projected depth (z-depth, m; 0 / NaN invalid). 1 where no normal can be estimated
/// (invalid depth, a one-pixel structure): there the distance stays projective.
void incidence_cosines(const float* depth, int width, int height, double fx, double fy, double cx, double cy,
                       const IncidenceOptions& options, std::vector<float>& out);

}  // namespace augplan::maps
