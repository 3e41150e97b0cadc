// augplan rrt — the OMPL classes that connect RRT* to a MapQuery and to our seeds.
// Private to the plugin family (OMPL types stay out of the public headers).
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <cstdint>

#include "augplan/rrt/map_validity.hpp"

namespace augplan::rrt::detail {

inline Eigen::Vector3d to_eigen(const ompl::base::State* s) {
  const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1], v->values[2]};
}

/// OMPL seeds are 32 bit; 0 is allowed.
std::uint_fast32_t ompl_seed(std::uint64_t seed, const char* purpose);

/// A state is valid when MapValidity says so (bounds, known, ESDF distance > radius).
class MapStateValidityChecker final : public ompl::base::StateValidityChecker {
 public:
  MapStateValidityChecker(const ompl::base::SpaceInformationPtr& si, const MapValidity& validity)
      : StateValidityChecker(si), validity_(validity) {}
  bool isValid(const ompl::base::State* s) const override { return validity_.valid(to_eigen(s)); }

 private:
  const MapValidity& validity_;
};

/// Straight-line motions checked at MapValidity::step() (half a voxel by default) instead of
/// OMPL's default resolution, which is a fraction of the space's extent and would skip voxels.
class VoxelMotionValidator final : public ompl::base::MotionValidator {
 public:
  VoxelMotionValidator(const ompl::base::SpaceInformationPtr& si, const MapValidity& validity)
      : MotionValidator(si), validity_(validity) {}
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  const MapValidity& validity_;
};

/// Uniform sampler of the bounds whose RNG is seeded by us, not by OMPL's global seed chain.
class SeededSampler final : public ompl::base::RealVectorStateSampler {
 public:
  SeededSampler(const ompl::base::StateSpace* space, std::uint_fast32_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// RRT* with its goal-bias RNG seeded by us.
class SeededRRTstar final : public ompl::geometric::RRTstar {
 public:
  SeededRRTstar(const ompl::base::SpaceInformationPtr& si, std::uint_fast32_t seed) : RRTstar(si) {
    rng_.setLocalSeed(seed);
  }
};

/// PathSimplifier whose random vertex pairs come from our seed.
class SeededSimplifier final : public ompl::geometric::PathSimplifier {
 public:
  SeededSimplifier(const ompl::base::SpaceInformationPtr& si, std::uint_fast32_t seed) : PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

}  // namespace augplan::rrt::detail
