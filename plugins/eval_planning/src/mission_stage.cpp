// plan.mission — the definition of a planning trial: a start and the goals, as messages.
#include <spdlog/spdlog.h>

#include "augplan/eval_planning/mission_generator.hpp"
#include "augplan/input_checks.hpp"
#include "augplan/messages.hpp"
#include "augplan/stage.hpp"

namespace augplan::evalplan {
namespace {

Eigen::Vector3d vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

bool uses_pair(const Params& p) { return p.has("pair"); }
bool generates(const Params& p) { return p.integer("generate") > 0; }

MissionOptions mission_options(const Params& p) {
  MissionOptions o;
  o.count = static_cast<int>(p.integer("generate"));
  o.height = p.real("waypoint_height");
  o.clearance = p.real("waypoint_clearance");
  o.radius = p.real("waypoint_radius");
  o.seed = static_cast<std::uint64_t>(p.integer("waypoint_seed"));
  if (o.radius > o.clearance)
    throw ParamError("waypoint_radius", "must not exceed waypoint_clearance (" + std::to_string(o.clearance) + " m)");
  return o;
}

void check_pair(const Params& p) {
  if (!p.has("waypoints") && !generates(p))
    throw ParamError("pair", "'pair' selects from 'waypoints' or generated waypoints ('generate'), neither is given");
  if (p.has("waypoints") && generates(p))
    throw ParamError("generate", "give either 'waypoints' or 'generate', not both");
  const std::size_t n = generates(p) ? static_cast<std::size_t>(p.integer("generate")) : p.get<DoubleMatrix>("waypoints").size();
  if (n < 2) throw ParamError("waypoints", "need at least 2 waypoints to form pairs");
  const auto k = p.integer("pair");
  if (k < 0 || static_cast<std::size_t>(k) >= n * (n - 1))
    throw ParamError("pair", "pair " + std::to_string(k) + " out of range: " + std::to_string(n) +
                                 " waypoints give pairs 0.." + std::to_string(n * (n - 1) - 1));
  if (p.has("start") || p.has("goal") || p.has("goals"))
    throw ParamError("pair", "give either 'pair' (with 'waypoints') or 'start' and goals, not both");
}

/// Start and goals from the parameters; a generated mission's come from the world later.
Eigen::Vector3d start_of(const Params& p) {
  if (generates(p)) return Eigen::Vector3d::Zero();
  if (uses_pair(p)) {
    const auto& w = p.get<DoubleMatrix>("waypoints");
    return vec3(w[ordered_pair(w.size(), static_cast<std::size_t>(p.integer("pair"))).first]);
  }
  return vec3(p.get<std::vector<double>>("start"));
}

std::vector<Eigen::Vector3d> goals_of(const Params& p) {
  std::vector<Eigen::Vector3d> g;
  if (generates(p)) return {Eigen::Vector3d::Zero()};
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
        tolerance_(ctx.params().real("tolerance")), sequence_(ctx.params().str("mode") == "sequence"),
        generate_(generates(ctx.params())) {}

  void process(Io& io) override {
    if (generate_ && !generated_) {
      // The mission is a function of the world only (and waypoint_seed), so every sensor variant
      // of a study flies the same pairs.
      auto world = io.input<WorldHandle>("world");
      if (!world || !world->world) return;
      const MissionOptions mo = mission_options(ctx_.params());
      Mission m;
      try {
        m = generate_mission(*world->world, mo);
      } catch (const MissionError& e) {
        throw std::runtime_error("plan.mission: world '" + world->world->name() + "': " + e.what());
      }
      const auto [i, j] = ordered_pair(m.waypoints.size(), static_cast<std::size_t>(ctx_.params().integer("pair")));
      start_ = m.waypoints[i];
      goals_ = {m.waypoints[j]};
      ctx_.log().info("generated mission: {} waypoints; pair {}: {} -> {}, shortest free path {:.2f} m",
                      m.waypoints.size(), ctx_.params().integer("pair"), i, j, m.geodesic[i][j]);
      generated_ = true;
    }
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
  bool generate_;
  bool generated_ = false;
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
      .latched_input<WorldHandle>("world", "the ground-truth world, for generated waypoints ('generate')", false)
      .output<Goal>("goal", "the current goal (id = index in the goal list, tolerance set)")
      .output<VehicleState>("start", "the start position (zero velocity), emitted once")
      // Positions within kMaxCoordinate: one far outside the world reaches Embree's rays (which abort).
      .param(ParamSpec::required("start", ParamType::DoubleList).make_optional().with_length(3)
                 .range(-kMaxCoordinate, kMaxCoordinate).in("m").describe(
          "start [x, y, z] (required unless 'pair' is given)"))
      .param(ParamSpec::matrix("waypoints").make_optional().with_length(3).range(-kMaxCoordinate, kMaxCoordinate)
                 .in("m").describe("candidate start/goal points [[x, y, z], ...] for 'pair'"))
      .param(ParamSpec::integer("pair", 0).make_optional().at_least(0).describe(
          "ordered pair k of the waypoints: start i = k / (n - 1), goal = the (k mod (n - 1))-th other one "
          "(n (n - 1) pairs, e.g. 42 for 7 waypoints)"))
      .param(ParamSpec::integer("generate", 0).range(0, 100).describe(
          "generate this many waypoints from the 'world' input instead of 'waypoints' (0 = off): clearance "
          ">= waypoint_clearance, spread by farthest-point sampling along free paths, every ordered pair "
          "connected for waypoint_radius (docs/online-planning.md, 'Missions for any world')"))
      .param(ParamSpec::real("waypoint_height", 1.2).range(0.0, 100.0).in("m").describe("world z of generated waypoints"))
      .param(ParamSpec::real("waypoint_clearance", 0.9).range(0.0, 10.0).in("m").describe(
          "least distance from a generated waypoint to any geometry"))
      .param(ParamSpec::real("waypoint_radius", 0.3).range(0.0, 10.0).in("m").describe(
          "collision radius every generated pair must be connected for"))
      .param(ParamSpec::integer("waypoint_seed", 1).at_least(0).describe("seed of the first generated waypoint"))
      .param(ParamSpec::reals("goal", {}).make_optional().with_length(3).range(-kMaxCoordinate, kMaxCoordinate)
                 .in("m").describe("a single goal [x, y, z]"))
      .param(ParamSpec::matrix("goals").make_optional().with_length(3).range(-kMaxCoordinate, kMaxCoordinate)
                 .in("m").describe("goals [[x, y, z], ...], after 'goal' when both are given"))
      .param(ParamSpec::real("tolerance", 1.0).range(1e-6, 1e3).in("m").describe("a goal is reached within this distance"))
      .param(ParamSpec::string("mode", "once").one_of({"once", "sequence"}).describe(
          "once: every goal on its own tick; sequence: the next goal when the current one is reached"))
      .checked_by([](const Params& p, PortTypes& t) {
        if (generates(p)) {
          (void)mission_options(p);
          if (!uses_pair(p)) throw ParamError("generate", "generated waypoints need 'pair' (which ordered pair to fly)");
          if (t.inputs.count("world") == 0) throw ParamError("generate", "'generate' needs input 'world' connected");
        }
        if (uses_pair(p)) check_pair(p);
        else if (!p.has("start")) throw ParamError("start", "plan.mission needs 'start' (or 'pair' with 'waypoints')");
        if (goals_of(p).empty()) throw ParamError("goals", "plan.mission needs 'goal' or a non-empty 'goals'");
        if (p.str("mode") == "sequence" && t.inputs.count("state") == 0)
          throw ParamError("mode", "mode 'sequence' needs input 'state' connected (the vehicle's state, e.g. a back edge)");
      });
}

}  // namespace augplan::evalplan
