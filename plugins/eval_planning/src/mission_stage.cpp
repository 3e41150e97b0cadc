// plan.mission — the definition of a planning trial: a start and the goals, as messages.
#include <spdlog/spdlog.h>

#include "augplan/messages.hpp"
#include "augplan/stage.hpp"

namespace augplan::evalplan {
namespace {

Eigen::Vector3d vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// Ordered pair k of n waypoints (n (n - 1) pairs, start-major): start i = k / (n - 1), goal the
// (k mod (n - 1))-th of the others — the paper's "7 * 6 = 42" trials.
std::pair<std::size_t, std::size_t> ordered_pair(std::size_t n, std::size_t k) {
  const std::size_t i = k / (n - 1), r = k % (n - 1);
  return {i, r < i ? r : r + 1};
}

bool uses_pair(const Params& p) { return p.has("pair"); }

void check_pair(const Params& p) {
  if (!p.has("waypoints")) throw ParamError("pair", "'pair' selects from 'waypoints', which is not given");
  const std::size_t n = p.get<DoubleMatrix>("waypoints").size();
  if (n < 2) throw ParamError("waypoints", "need at least 2 waypoints to form pairs");
  const auto k = p.integer("pair");
  if (k < 0 || static_cast<std::size_t>(k) >= n * (n - 1))
    throw ParamError("pair", "pair " + std::to_string(k) + " out of range: " + std::to_string(n) +
                                 " waypoints give pairs 0.." + std::to_string(n * (n - 1) - 1));
  if (p.has("start") || p.has("goal") || p.has("goals"))
    throw ParamError("pair", "give either 'pair' (with 'waypoints') or 'start' and goals, not both");
}

Eigen::Vector3d start_of(const Params& p) {
  if (uses_pair(p)) {
    const auto& w = p.get<DoubleMatrix>("waypoints");
    return vec3(w[ordered_pair(w.size(), static_cast<std::size_t>(p.integer("pair"))).first]);
  }
  return vec3(p.get<std::vector<double>>("start"));
}

std::vector<Eigen::Vector3d> goals_of(const Params& p) {
  std::vector<Eigen::Vector3d> g;
  if (uses_pair(p)) {
    const auto& w = p.get<DoubleMatrix>("waypoints");
    g.push_back(vec3(w[ordered_pair(w.size(), static_cast<std::size_t>(p.integer("pair"))).second]));
    return g;
  }
  if (p.has("goal")) g.push_back(vec3(p.get<std::vector<double>>("goal")));
  if (p.has("goals"))
    for (const auto& row : p.get<DoubleMatrix>("goals")) g.push_back(vec3(row));
  return g;
}

class MissionStage final : public Stage {
 public:
  explicit MissionStage(StageContext& ctx)
      : ctx_(ctx), start_(start_of(ctx.params())), goals_(goals_of(ctx.params())),
        tolerance_(ctx.params().real("tolerance")), sequence_(ctx.params().str("mode") == "sequence") {}

  void process(Io& io) override {
    if (!started_) {
      auto s = io.make<VehicleState>();
      s->position = start_;
      io.emit<VehicleState>("start", std::move(s));
      started_ = true;
    }
    if (!sequence_) {
      // once: goal k on the k-th call, all from the same start (independent trials).
      emit_goal(io);
      if (next_ == goals_.size()) end(io, "all goals issued");
      return;
    }
    if (next_ == 0) {
      emit_goal(io);
      return;
    }
    auto state = io.input<VehicleState>("state");
    if (!state || (state->position - goals_[next_ - 1]).norm() > tolerance_) return;
    ctx_.log().info("goal {} reached at t = {:.2f} s", next_ - 1, io.time());
    if (next_ == goals_.size()) {
      end(io, "last goal reached");
      return;
    }
    emit_goal(io);
  }

 private:
  void emit_goal(Io& io) {
    auto g = io.make<Goal>();
    g->position = goals_[next_];
    g->tolerance = tolerance_;
    g->id = static_cast<int>(next_);
    io.emit<Goal>("goal", std::move(g));
    ++next_;
  }
  void end(Io& io, const char* why) {
    ctx_.log().info("mission over: {}", why);
    io.end_of_stream();
  }

  StageContext& ctx_;
  Eigen::Vector3d start_;
  std::vector<Eigen::Vector3d> goals_;
  double tolerance_;
  bool sequence_;
  bool started_ = false;
  std::size_t next_ = 0;
};

}  // namespace

StageSpec mission_spec() {
  return StageSpec::of<MissionStage>(
             "plan.mission",
             "The trial definition: emits the start (a VehicleState, on the first tick) and the goals. "
             "mode once: goal k on tick k, all from the start (independent planning trials), then the "
             "stream ends. mode sequence: goal 0 first, the next one when the vehicle ('state') is within "
             "tolerance of the current one; the stream ends when the last goal is reached. The mission keeps the "
             "run alive until its stream ends (it drives the run, like a source), so an online trial lasts "
             "until the last goal is reached or an evaluator stops it (eval.planning max_time).")
      .drives_the_run()
      .latched_input<VehicleState>("state", "the vehicle's state (a back edge), for mode sequence", false)
      .output<Goal>("goal", "the current goal (id = index in the goal list, tolerance set)")
      .output<VehicleState>("start", "the start position (zero velocity), emitted once")
      .param(ParamSpec::required("start", ParamType::DoubleList).make_optional().with_length(3).in("m").describe(
          "start [x, y, z] (required unless 'pair' is given)"))
      .param(ParamSpec::matrix("waypoints").make_optional().with_length(3).in("m").describe(
          "candidate start/goal points [[x, y, z], ...] for 'pair'"))
      .param(ParamSpec::integer("pair", 0).make_optional().at_least(0).describe(
          "ordered pair k of the waypoints: start i = k / (n - 1), goal = the (k mod (n - 1))-th other one "
          "(n (n - 1) pairs, e.g. 42 for 7 waypoints)"))
      .param(ParamSpec::reals("goal", {}).make_optional().with_length(3).in("m").describe("a single goal [x, y, z]"))
      .param(ParamSpec::matrix("goals").make_optional().with_length(3).in("m").describe(
          "goals [[x, y, z], ...], after 'goal' when both are given"))
      .param(ParamSpec::real("tolerance", 1.0).range(1e-6, 1e3).in("m").describe("a goal is reached within this distance"))
      .param(ParamSpec::string("mode", "once").one_of({"once", "sequence"}).describe(
          "once: every goal on its own tick; sequence: the next goal when the current one is reached"))
      .checked_by([](const Params& p, PortTypes& t) {
        if (uses_pair(p)) check_pair(p);
        else if (!p.has("start")) throw ParamError("start", "plan.mission needs 'start' (or 'pair' with 'waypoints')");
        if (goals_of(p).empty()) throw ParamError("goals", "plan.mission needs 'goal' or a non-empty 'goals'");
        if (p.str("mode") == "sequence" && t.inputs.count("state") == 0)
          throw ParamError("mode", "mode 'sequence' needs input 'state' connected (the vehicle's state, e.g. a back edge)");
      });
}

}  // namespace augplan::evalplan
