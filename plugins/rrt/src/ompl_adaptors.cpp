#include "ompl_adaptors.hpp"

#include "augplan/rng.hpp"

namespace augplan::rrt::detail {

std::uint_fast32_t ompl_seed(std::uint64_t seed, const char* purpose) {
  return static_cast<std::uint_fast32_t>(derive_seed(seed, purpose) & 0xffffffffu);
}

bool VoxelMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const {
  // s1 is valid by OMPL's contract; s2 and everything between are checked.
  const bool ok = !validity_.first_invalid(to_eigen(s1), to_eigen(s2));
  (ok ? valid_ : invalid_)++;
  return ok;
}

bool VoxelMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                       std::pair<ompl::base::State*, double>& last_valid) const {
  const auto f = validity_.first_invalid(to_eigen(s1), to_eigen(s2));
  if (!f) {
    valid_++;
    return true;
  }
  if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, *f, last_valid.first);
  last_valid.second = *f;
  invalid_++;
  return false;
}

}  // namespace augplan::rrt::detail
