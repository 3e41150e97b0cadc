// plan.local_explorer — the online receding-horizon planner for unknown space (docs/online-planning.md).
#include <spdlog/spdlog.h>

#include <chrono>
#include <stdexcept>

#include "augplan/explore/local_explorer.hpp"
#include "augplan/heading_command.hpp"
#include "augplan/messages.hpp"
#include "augplan/stage.hpp"

namespace augplan::explore {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

ExplorerOptions options_from(const Params& p) {
  ExplorerOptions o;
  GoalSelectionOptions& s = o.selection;
  s.horizon = p.real("horizon");
  s.min_step = p.real("min_step");
  s.n_random = static_cast<int>(p.integer("n_candidates"));
  s.n_directions = static_cast<int>(p.integer("n_directions"));
  s.max_climb = p.real("max_climb");
  s.w_progress = p.real("w_progress");
  s.w_gain = p.real("w_gain");
  s.w_clearance = p.real("w_clearance");
  s.clearance_target = p.real("clearance_target");
  s.sensor_range = p.real("sensor_range");
  s.hfov = p.real("hfov_deg") * kDegToRad;
  s.vfov = p.real("vfov_deg") * kDegToRad;
  s.camera_pitch = p.real("camera_pitch") * kDegToRad;
  s.rays_h = static_cast<int>(p.integer("gain_rays_h"));
  s.rays_v = static_cast<int>(p.integer("gain_rays_v"));
  o.loco.collision_radius = p.real("collision_radius");
  o.loco.v_max = p.real("v_max");
  o.loco.a_max = p.real("a_max");
  o.loco.w_smooth = p.real("w_smooth");
  o.loco.w_collision = p.real("w_collision");
  o.loco.potential_margin = p.real("potential_margin");
  o.loco.max_iterations = static_cast<int>(p.integer("loco_iterations"));
  o.max_attempts = static_cast<int>(p.integer("max_attempts"));
  o.goal_tolerance = p.real("goal_tolerance");
  o.safety_margin = p.real("safety_margin");
  o.use_guidance = p.boolean("use_guidance");
  o.guidance.resolution = p.real("guidance_resolution");
  o.guidance.margin = p.real("guidance_margin");
  o.guidance.cover_map = p.boolean("guidance_cover_map");
  o.guidance.max_extent = p.real("guidance_max_extent");
  o.guidance.clearance = p.real("guidance_clearance");
  o.heading_lookahead = p.real("heading_lookahead");
  o.heading_min_speed = p.real("heading_min_speed");
  o.scan_step = p.real("scan_step_deg") * 3.14159265358979323846 / 180.0;
  o.guidance.clearance_weight = p.real("guidance_clearance_weight");
  o.stuck_time = p.real("stuck_time");
  o.stuck_distance = p.real("stuck_distance");
  o.stuck_gain_scale = p.real("stuck_gain_scale");
  s.w_visited = p.real("w_visited");
  s.visited_radius = p.real("visited_radius");
  o.selection.collision_radius = o.loco.collision_radius + o.safety_margin;
  o.guidance.radius = o.loco.collision_radius;
  try {
    validate(o);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const auto colon = what.find(':');
    throw ParamError(colon == std::string::npos ? "horizon" : what.substr(0, colon), what);
  }
  return o;
}

class LocalExplorerStage final : public Stage {
 public:
  explicit LocalExplorerStage(StageContext& ctx)
      : ctx_(ctx), explorer_(options_from(ctx.params()), ctx.seed()),
        replan_every_(ctx.params().integer("replan_every")) {
    const Params& p = ctx.params();
    if (p.has("goal")) {
      const auto& g = p.get<std::vector<double>>("goal");
      fixed_goal_ = Eigen::Vector3d(g[0], g[1], g[2]);
    }
    if (!fixed_goal_ && ctx.port_types().inputs.count("goal") == 0)
      throw ParamError("goal", "plan.local_explorer needs a goal: connect the 'goal' input or set the 'goal' parameter");
  }

  void process(Io& io) override {
    auto st = io.input<VehicleState>("state");
    auto mh = io.input<MapHandle>("map");
    if (!st || !mh || !mh->map) return;
    Eigen::Vector3d goal;
    int goal_id = 0;
    if (auto g = io.input<Goal>("goal")) {
      goal = g->position;
      goal_id = g->id;
    } else if (fixed_goal_) {
      goal = *fixed_goal_;
    } else {
      return;  // the goal input has not delivered yet
    }
    if (calls_++ % replan_every_ != 0) return;

    // Plan from the state at this tick. A back-edge state is one tick old: the vehicle tracks
    // our last trajectory perfectly, so evaluate that one now instead.
    VehicleState start = *st;
    const auto& cur = explorer_.current();
    if (st->stamp < io.time() - 1e-9 && cur && !cur->empty()) {
      const double tau = std::min(io.time() - cur->t_start, cur->duration());
      start.position = cur->evaluate(tau, 0);
      start.velocity = tau < cur->duration() ? cur->evaluate(tau, 1) : Eigen::Vector3d::Zero();
      start.acceleration = tau < cur->duration() ? cur->evaluate(tau, 2) : Eigen::Vector3d::Zero();
    }

    const auto t0 = std::chrono::steady_clock::now();
    const ReplanResult r = explorer_.replan(*mh->map, io.time(), start, goal, goal_id);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++counts_[static_cast<int>(r.outcome)];
    if (goal_id != planning_goal_) planning_goal_ = goal_id, planning_ms_ = 0.0;
    planning_ms_ += ms;

    if (r.trajectory) io.emit<Trajectory>("trajectory", r.trajectory);
    if (r.heading) {
      auto h = io.make<HeadingCommand>();
      h->yaw = *r.heading;
      io.emit<HeadingCommand>("heading", std::shared_ptr<const HeadingCommand>(std::move(h)));
    }
    // One "reached" record per goal, not one per tick while hovering there.
    const bool repeat_reached = r.outcome == ReplanOutcome::Reached && reached_goal_ == goal_id;
    if (r.outcome == ReplanOutcome::Reached) reached_goal_ = goal_id;
    else reached_goal_.reset();
    if (repeat_reached) return;
    auto rep = io.make<Metrics>();
    rep->label("status", to_string(r.outcome));
    if (r.chosen) rep->label("candidate", to_string(r.chosen->kind));
    rep->set("goal_id", goal_id);
    rep->set("n_candidates", r.n_candidates);
    rep->set("attempts", r.attempts);
    rep->set("stuck", r.stuck ? 1 : 0);
    rep->set("escape", r.escape ? 1 : 0);
    rep->set("score", r.chosen ? r.chosen->score : 0.0);
    rep->set("progress", r.chosen ? r.chosen->progress : 0.0);
    rep->set("gain", r.chosen ? r.chosen->gain : 0.0);
    rep->set("distance_to_goal", (goal - start.position).norm());
    rep->set("replan_ms", ms);
    rep->set("planning_ms", planning_ms_);  // total for this goal, as eval.planning reads it
    io.emit<Metrics>("report", std::shared_ptr<const Metrics>(std::move(rep)));
  }

  void finish() override {
    Metrics m;
    m.label("summary", "local_explorer");
    for (int k = 0; k < 4; ++k)
      m.set(std::string(to_string(static_cast<ReplanOutcome>(k))), counts_[k]);
    ctx_.report(m);
  }

 private:
  StageContext& ctx_;
  LocalExplorer explorer_;
  std::int64_t replan_every_;
  std::optional<Eigen::Vector3d> fixed_goal_;
  std::int64_t calls_ = 0;
  std::optional<int> reached_goal_;
  long counts_[4] = {0, 0, 0, 0};
  int planning_goal_ = -1;
  double planning_ms_ = 0.0;
};

}  // namespace

StageSpec local_explorer_spec() {
  return StageSpec::of<LocalExplorerStage>(
             "plan.local_explorer",
             "Online receding-horizon planner for unknown space (Oleynikova et al. 2018 style): every "
             "replan_every calls it scores intermediate goals in known free space around the vehicle by "
             "progress toward the goal, expected information gain (unobserved space in the view frustum) "
             "and clearance, plans a 3-segment loco trajectory to the best ones in turn and sends the "
             "first that is collision free in the map (unknown = occupied). Fallback: keep the current "
             "trajectory while it stays collision free, else brake to rest (status NoPath).")
      .input<VehicleState>("state", "vehicle state (sim.mav state; a back edge is extrapolated along our last trajectory)")
      .latched_input<MapHandle>("map", "planning map (map.tsdf)")
      .latched_input<Goal>("goal", "navigation goal (plan.mission); overrides the goal parameter", false)
      .output<Trajectory>("trajectory", "t_start = this tick, status Success or NoPath (stop), goal_id of the goal")
      .output<HeadingCommand>("heading", "heading to turn to (connect to sim.mav with yaw: command): along the plan when moving, toward the candidate, or turning to look around when nothing in view is free to go to")
      .output<Metrics>("report", "per re-plan: status, candidate, n_candidates, attempts, stuck, escape, score, progress, gain, distance_to_goal, replan_ms, planning_ms (total for the goal)")
      .param(ParamSpec::reals("goal", {}).with_length(3).make_optional().in("m").describe("fixed goal [x, y, z] when no goal input is connected"))
      .param(ParamSpec::real("horizon", 2.0).range(0.1, 50).in("m").describe("farthest intermediate goal from the vehicle"))
      .param(ParamSpec::real("min_step", 0.5).range(0.01, 50).in("m").describe("nearest random / direction candidate"))
      .param(ParamSpec::integer("n_candidates", 24).range(0, 10000).describe("random candidates per re-plan (seeded by the pipeline)"))
      .param(ParamSpec::integer("n_directions", 8).range(0, 360).describe("extra candidates at the horizon in evenly spaced horizontal directions"))
      .param(ParamSpec::real("max_climb", 0.3).range(0, 10).in("m").describe("largest height change of a random candidate"))
      .param(ParamSpec::real("collision_radius", 0.4).range(0.01, 10).in("m").describe("robot radius: required map distance everywhere"))
      .param(ParamSpec::real("v_max", 1.0).range(0.01, 20).in("m/s").describe("speed limit for segment times"))
      .param(ParamSpec::real("a_max", 1.0).range(0.01, 50).in("m/s^2").describe("acceleration limit for segment times and braking"))
      .param(ParamSpec::real("w_progress", 1.0).range(0, 1e6).in("1/m").describe("score per metre of progress toward the goal"))
      .param(ParamSpec::real("w_gain", 1.0).range(0, 1e6).describe("score of a view that is entirely unobserved"))
      .param(ParamSpec::real("w_clearance", 0.5).range(0, 1e6).describe("score penalty at zero clearance (linear to clearance_target)"))
      .param(ParamSpec::real("clearance_target", 1.0).range(0, 100).in("m").describe("clearance from which no penalty applies"))
      .param(ParamSpec::real("sensor_range", 3.0).range(0.1, 100).in("m").describe("length of the information-gain rays"))
      .param(ParamSpec::real("hfov_deg", 69.4).range(1, 359).in("deg").describe("horizontal field of view of the gain frustum"))
      .param(ParamSpec::real("vfov_deg", 54.8).range(1, 179).in("deg").describe("vertical field of view of the gain frustum"))
      .param(ParamSpec::real("camera_pitch", 0.0).range(-90, 90).in("deg").describe("camera pitch (positive = down), as sim.mav's"))
      .param(ParamSpec::integer("gain_rays_h", 7).range(1, 1000).describe("gain rays across the horizontal field of view"))
      .param(ParamSpec::integer("gain_rays_v", 3).range(1, 1000).describe("gain rays across the vertical field of view"))
      .param(ParamSpec::real("w_smooth", 0.1).range(0, 1e6).describe("loco smoothness weight w_d"))
      .param(ParamSpec::real("w_collision", 10.0).range(0, 1e6).describe("loco collision weight w_c"))
      .param(ParamSpec::real("potential_margin", 0.5).range(0, 100).in("m").describe("loco potential epsilon = collision_radius + this"))
      .param(ParamSpec::integer("loco_iterations", 100).range(1, 100000).describe("loco solver iterations"))
      .param(ParamSpec::integer("max_attempts", 4).range(1, 1000).describe("loco plans tried per re-plan, best candidates first"))
      .param(ParamSpec::integer("replan_every", 1).range(1, 100000).describe("re-plan on every N-th call (calls follow the state input)"))
      .param(ParamSpec::real("goal_tolerance", 0.3).range(0, 100).in("m").describe("no planning within this distance of the goal"))
      .param(ParamSpec::real("safety_margin", 0.0).range(0, 10).in("m").describe("added to collision_radius in the hard checks (candidates, trajectories), e.g. half a voxel for the ESDF's discretisation error"))
      .param(ParamSpec::boolean("use_guidance", true).describe("measure progress along the optimistic cost-to-go (unobserved = free, observed obstacles block) instead of the straight line; adds candidates down its path"))
      .param(ParamSpec::real("guidance_resolution", 0.2).range(0.02, 5).in("m").describe("cell size of the cost-to-go grid"))
      .param(ParamSpec::real("guidance_margin", 3.0).range(0, 100).in("m").describe("the cost-to-go grid extends this far beyond the vehicle-goal box"))
      .param(ParamSpec::boolean("guidance_cover_map", true).describe("the cost-to-go grid also covers the map's bounds (detours beyond the vehicle-goal box)"))
      .param(ParamSpec::real("guidance_max_extent", 60.0).range(1, 1000).in("m").describe("largest side of the cost-to-go grid"))
      .param(ParamSpec::real("heading_lookahead", 0.5).range(0, 10).in("s").describe("heading output: the planned velocity this far ahead"))
      .param(ParamSpec::real("heading_min_speed", 0.25).range(0, 10).in("m/s").describe("heading output: slower than this, look toward the chosen candidate (or scan when there is none)"))
      .param(ParamSpec::real("scan_step_deg", 57.3).range(0, 180).in("deg").describe("heading output: turn per re-plan while nothing in view is free to go to"))
      .param(ParamSpec::real("guidance_clearance", 1.0).range(0, 10).in("m").describe("cost-to-go steps closer than this to an observed obstacle cost more (the guide keeps to the middle of corridors and doors); 0 = plain shortest paths"))
      .param(ParamSpec::real("guidance_clearance_weight", 2.0).range(0, 100).describe("extra cost factor of a step at an obstacle, falling linearly to 0 at guidance_clearance"))
      .param(ParamSpec::real("stuck_time", 8.0).range(0, 1e4).in("s").describe("stuck detector window (0 = off)"))
      .param(ParamSpec::real("stuck_distance", 0.75).range(0, 100).in("m").describe("stuck when the vehicle stayed this close to where it was stuck_time ago"))
      .param(ParamSpec::real("stuck_gain_scale", 3.0).range(0, 1e6).describe("w_gain multiplier while stuck"))
      .param(ParamSpec::real("w_visited", 1.0).range(0, 1e6).describe("score penalty, while stuck, for candidates on the recent trail"))
      .param(ParamSpec::real("visited_radius", 0.75).range(0.01, 100).in("m").describe("length scale of the visited penalty"))
      .checked_by([](const Params& p, PortTypes&) { options_from(p); });
}

}  // namespace augplan::explore
