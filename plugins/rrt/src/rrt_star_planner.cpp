#include "augplan/rrt/rrt_star_planner.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <mutex>

#include "augplan/rrt/map_validity.hpp"
#include "ompl_adaptors.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace augplan::rrt {

const char* to_string(Termination t) {
  switch (t) {
    case Termination::None: return "none";
    case Termination::TimeLimit: return "time_limit";
    case Termination::Iterations: return "max_iterations";
    case Termination::FirstSolution: return "first_solution";
  }
  return "?";
}

namespace {

/// OMPL prints to stdout by default; its messages go to spdlog instead.
class SpdlogOutputHandler final : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    switch (level) {
      case ompl::msg::LOG_ERROR: spdlog::error("[ompl] {}", text); break;
      case ompl::msg::LOG_WARN: spdlog::warn("[ompl] {}", text); break;
      default: spdlog::debug("[ompl] {}", text); break;
    }
  }
};

std::string fmt_point(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.3f, %.3f, %.3f]", p.x(), p.y(), p.z());
  return buf;
}

double polyline_length(const std::vector<Eigen::Vector3d>& w) {
  double l = 0;
  for (std::size_t i = 1; i < w.size(); ++i) l += (w[i] - w[i - 1]).norm();
  return l;
}

std::vector<Eigen::Vector3d> waypoints_of(const og::PathGeometric& path) {
  std::vector<Eigen::Vector3d> w;
  w.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) w.push_back(detail::to_eigen(path.getState(i)));
  return w;
}

bool path_valid(const MapValidity& v, const std::vector<Eigen::Vector3d>& w) {
  if (w.empty() || !v.valid(w.front())) return false;
  for (std::size_t i = 1; i < w.size(); ++i)
    if (v.first_invalid(w[i - 1], w[i])) return false;
  return true;
}

}  // namespace

void route_ompl_messages() {
  static std::once_flag once;
  std::call_once(once, [] {
    static SpdlogOutputHandler handler;
    ompl::msg::useOutputHandler(&handler);
    // OMPL's informational chatter ("Started planning with ...") is noise in a pipeline log.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  });
}

RrtStarResult plan_rrt_star(const MapQuery& map, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                            const RrtStarOptions& o) {
  route_ompl_messages();
  const auto t0 = std::chrono::steady_clock::now();
  RrtStarResult r;
  auto finish = [&](PlanStatus s, std::string detail) {
    r.status = s;
    r.detail = std::move(detail);
    r.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };

  const MapValidity validity(map, o.collision_radius, o.bounds, o.check_step);
  const Eigen::AlignedBox3d& box = validity.bounds();
  if (box.isEmpty() || !((box.max() - box.min()).array() > 0).all())
    return finish(PlanStatus::Failed, "the planning bounds (map bounds ∩ 'bounds') are empty");
  if (!validity.valid(start))
    return finish(PlanStatus::StartInvalid, "start " + fmt_point(start) + " is " + validity.explain(start));
  if (!validity.valid(goal))
    return finish(PlanStatus::GoalInvalid, "goal " + fmt_point(goal) + " is " + validity.explain(goal));

  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, box.min()[i]);
    bounds.setHigh(i, box.max()[i]);
  }
  space->setBounds(bounds);
  const auto sampler_seed = detail::ompl_seed(o.seed, "rrt_star.sampler");
  space->setStateSamplerAllocator([sampler_seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<detail::SeededSampler>(s, sampler_seed);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<detail::MapStateValidityChecker>(si, validity));
  si->setMotionValidator(std::make_shared<detail::VoxelMotionValidator>(si, validity));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> s_start(space), s_goal(space);
  for (int i = 0; i < 3; ++i) {
    s_start[i] = start[i];
    s_goal[i] = goal[i];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s_start, s_goal);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  // RRT* stores its solution in the problem definition only when solve() returns, so an
  // "exact solution exists" termination condition never fires inside it; an infinite cost
  // threshold makes RRT* itself stop at the first solution (any finite cost satisfies it).
  if (o.stop_at_first_solution) objective->setCostThreshold(objective->infiniteCost());
  pdef->setOptimizationObjective(objective);

  auto planner = std::make_shared<detail::SeededRRTstar>(si, detail::ompl_seed(o.seed, "rrt_star.goal_bias"));
  planner->setGoalBias(o.goal_bias);
  if (o.range > 0) planner->setRange(o.range);
  planner->setProblemDefinition(pdef);
  planner->setup();

  // Wall-clock limit OR iteration budget (the first solution: see the cost threshold above).
  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(o.time_limit);
  if (o.max_iterations > 0) {
    const auto max_it = static_cast<unsigned int>(o.max_iterations);
    const og::RRTstar* p = planner.get();
    ptc = ob::plannerOrTerminationCondition(ptc, ob::PlannerTerminationCondition([p, max_it] {
                                              return p->numIterations() >= max_it;
                                            }));
  }

  const ob::PlannerStatus status = planner->solve(ptc);
  r.iterations = planner->numIterations();
  {
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    r.tree_vertices = data.numVertices();
  }
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution();
  if (o.max_iterations > 0 && r.iterations >= o.max_iterations)
    r.termination = Termination::Iterations;
  else if (exact && o.stop_at_first_solution)
    r.termination = Termination::FirstSolution;
  else
    r.termination = Termination::TimeLimit;

  if (status == ob::PlannerStatus::INVALID_START) return finish(PlanStatus::StartInvalid, "OMPL rejected the start");
  if (status == ob::PlannerStatus::INVALID_GOAL) return finish(PlanStatus::GoalInvalid, "OMPL rejected the goal");
  if (!exact) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "no path to the goal after %lld iterations (%s)",
                  static_cast<long long>(r.iterations), to_string(r.termination));
    if (status != ob::PlannerStatus::TIMEOUT && status != ob::PlannerStatus::APPROXIMATE_SOLUTION)
      return finish(PlanStatus::Failed, std::string("OMPL status: ") + status.asString());
    // A bounded iteration budget is a reproducible "searched and found nothing"; the clock is a timeout.
    return finish(r.termination == Termination::Iterations ? PlanStatus::NoPath : PlanStatus::Timeout, buf);
  }

  auto* solution = pdef->getSolutionPath()->as<og::PathGeometric>();
  r.solution_cost = solution->length();
  r.raw_waypoints = static_cast<std::int64_t>(solution->getStateCount());
  std::vector<Eigen::Vector3d> best = waypoints_of(*solution);
  if (o.simplify) {
    og::PathGeometric simplified(*solution);
    detail::SeededSimplifier simplifier(si, detail::ompl_seed(o.seed, "rrt_star.simplifier"));
    simplifier.reduceVertices(simplified);
    simplifier.shortcutPath(simplified);
    simplifier.reduceVertices(simplified);
    std::vector<Eigen::Vector3d> w = waypoints_of(simplified);
    w.front() = start;
    w.back() = goal;
    if (path_valid(validity, w)) best = std::move(w);
  }
  // Exact endpoints (the goal region has OMPL's epsilon tolerance), then the final re-check: the
  // contract "every returned point and segment is valid" holds independently of OMPL.
  best.front() = start;
  best.back() = goal;
  if (!path_valid(validity, best)) return finish(PlanStatus::Failed, "RRT* path failed the final collision re-check");
  r.waypoints = std::move(best);
  r.path_length = polyline_length(r.waypoints);
  return finish(PlanStatus::Success, "");
}

}  // namespace augplan::rrt
