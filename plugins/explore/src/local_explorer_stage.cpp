// plan.local_explorer — the online receding-horizon planner for unknown space (docs/online-planning.md).
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <stdexcept>

#include "augplan/explore/local_explorer.hpp"
#include "augplan/heading_command.hpp"
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"

namespace augplan::explore {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;  // hfov, vfov, camera_pitch; scan_step is * pi / 180 (same bits as ever)

constexpr Input<VehicleState> kState{"state"};
constexpr Input<MapHandle> kMap{"map"};
constexpr Input<Goal> kGoal{"goal"};
constexpr Output<Trajectory> kTrajectory{"trajectory"};
constexpr Output<HeadingCommand> kHeading{"heading"};
constexpr Output<Metrics> kReport{"report"};

/// The planner's options with the stage's defaults where they differ from the library's.
ExplorerOptions stage_defaults() {
  ExplorerOptions o;
  o.selection.max_climb = 0.3;
  o.selection.hfov = 69.4 * kDegToRad;
  o.selection.vfov = 54.8 * kDegToRad;
  o.loco.collision_radius = 0.4;
  o.scan_step = 57.3 * kPi / 180.0;
  return o;
}

/// plan.local_explorer's parameters: the planner's options held whole (angles in radians,
/// bound under names in degrees) and the stage's own.
struct LocalExplorerParams {
  std::optional<Eigen::Vector3d> goal;
  std::int64_t replan_every = 1;
  ExplorerOptions explorer = stage_defaults();

  /// The options the planner gets: loco's collision radius is the planner's one radius.
  ExplorerOptions options() const {
    ExplorerOptions o = explorer;
    o.selection.collision_radius = o.loco.collision_radius + o.safety_margin;
    o.guidance.radius = o.loco.collision_radius;
    return o;
  }

  /// The planner's own checks, reported at the parameter its message names ("<name>: why").
  void validate() const {
    try {
      explore::validate(options());
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      const auto colon = what.find(':');
      throw ParamError(colon == std::string::npos ? "horizon" : what.substr(0, colon), what);
    }
  }
};

const ParamSet<LocalExplorerParams>& local_explorer_params() {
  using P = LocalExplorerParams;
  using E = ExplorerOptions;
  using S = GoalSelectionOptions;
  using L = trajectory::LocoOptions;
  using G = CostToGoOptions;
  constexpr auto sel = &E::selection;
  constexpr auto loco = &E::loco;
  constexpr auto guide = &E::guidance;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("goal", &P::goal).in("m").describe("fixed goal [x, y, z] when no goal input is connected")
      .bind("horizon", &P::explorer, sel, &S::horizon).range(0.1, 50).in("m").describe("farthest intermediate goal from the vehicle")
      .bind("min_step", &P::explorer, sel, &S::min_step).range(0.01, 50).in("m").describe("nearest random / direction candidate")
      .bind("n_candidates", &P::explorer, sel, &S::n_random).range(0, 10000).describe("random candidates per re-plan (seeded by the pipeline)")
      .bind("n_directions", &P::explorer, sel, &S::n_directions).range(0, 360).describe("extra candidates at the horizon in evenly spaced horizontal directions")
      .bind("max_climb", &P::explorer, sel, &S::max_climb).range(0, 10).in("m").describe("largest height change of a random candidate")
      .bind("collision_radius", &P::explorer, loco, &L::collision_radius).range(0.01, 10).in("m").describe("robot radius: required map distance everywhere")
      .bind("v_max", &P::explorer, loco, &L::v_max).range(0.01, 20).in("m/s").describe("speed limit for segment times")
      .bind("a_max", &P::explorer, loco, &L::a_max).range(0.01, 50).in("m/s^2").describe("acceleration limit for segment times and braking")
      .bind("w_progress", &P::explorer, sel, &S::w_progress).range(0, 1e6).in("1/m").describe("score per metre of progress toward the goal")
      .bind("w_gain", &P::explorer, sel, &S::w_gain).range(0, 1e6).describe("score of a view that is entirely unobserved")
      .bind("w_clearance", &P::explorer, sel, &S::w_clearance).range(0, 1e6).describe("score penalty at zero clearance (linear to clearance_target)")
      .bind("clearance_target", &P::explorer, sel, &S::clearance_target).range(0, 100).in("m").describe("clearance from which no penalty applies")
      .bind("sensor_range", &P::explorer, sel, &S::sensor_range).range(0.1, 100).in("m").describe("length of the information-gain rays")
      .bind("hfov_deg", &P::explorer, sel, &S::hfov).scaled(kDegToRad).range(1, 359).in("deg").describe("horizontal field of view of the gain frustum")
      .bind("vfov_deg", &P::explorer, sel, &S::vfov).scaled(kDegToRad).range(1, 179).in("deg").describe("vertical field of view of the gain frustum")
      .bind("camera_pitch", &P::explorer, sel, &S::camera_pitch).scaled(kDegToRad).range(-90, 90).in("deg").describe("camera pitch (positive = down), as sim.mav's")
      .bind("gain_rays_h", &P::explorer, sel, &S::rays_h).range(1, 1000).describe("gain rays across the horizontal field of view")
      .bind("gain_rays_v", &P::explorer, sel, &S::rays_v).range(1, 1000).describe("gain rays across the vertical field of view")
      .bind("w_smooth", &P::explorer, loco, &L::w_smooth).range(0, 1e6).describe("loco smoothness weight w_d")
      .bind("w_collision", &P::explorer, loco, &L::w_collision).range(0, 1e6).describe("loco collision weight w_c")
      .bind("potential_margin", &P::explorer, loco, &L::potential_margin).range(0, 100).in("m").describe("loco potential epsilon = collision_radius + this")
      .bind("loco_iterations", &P::explorer, loco, &L::max_iterations).range(1, 100000).describe("loco solver iterations")
      .bind("max_attempts", &P::explorer, &E::max_attempts).range(1, 1000).describe("loco plans tried per re-plan, best candidates first")
      .bind("replan_every", &P::replan_every).range(1, 100000).describe("re-plan on every N-th call (calls follow the state input)")
      .bind("goal_tolerance", &P::explorer, &E::goal_tolerance).range(0, 100).in("m").describe("no planning within this distance of the goal")
      .bind("safety_margin", &P::explorer, &E::safety_margin).range(0, 10).in("m").describe("added to collision_radius in the hard checks (candidates, trajectories), e.g. half a voxel for the ESDF's discretisation error")
      .bind("uncertainty_scales", &P::explorer, &E::uncertainty_scales).range(0, 10).describe("loco optimises plans as if each surface with a Laplace scale b (map.tsdf's surface_scale) were this many b nearer; a plan that then passes only in the map's own distances is still sent (report: uncertain). 0 = off")
      .bind("uncertain_v_max", &P::explorer, &E::uncertain_v_max).at_least(0.0).in("m/s").describe("with uncertainty_scales > 0: an uncertain plan is planned again at this top speed and sent when that one passes the map's check too (slow near surfaces the network was unsure of); 0 = off")
      .bind("evasive_stop", &P::explorer, &E::evasive_stop).describe("when the vehicle must brake and the straight stop comes within the radius in the map, move its rest point horizontally (sideways, or back for a harder stop, up to 2 a_max) to where the map leaves the most room, and make a stop that the map has since made unsafe again from the current state; false = the straight stop, flown to rest")
      .bind("use_guidance", &P::explorer, &E::use_guidance).describe("measure progress along the optimistic cost-to-go (unobserved = free, observed obstacles block) instead of the straight line; adds candidates down its path")
      .bind("guidance_resolution", &P::explorer, guide, &G::resolution).range(0.02, 5).in("m").describe("cell size of the cost-to-go grid")
      .bind("guidance_margin", &P::explorer, guide, &G::margin).range(0, 100).in("m").describe("the cost-to-go grid extends this far beyond the vehicle-goal box")
      .bind("guidance_cover_map", &P::explorer, guide, &G::cover_map).describe("the cost-to-go grid also covers the map's bounds (detours beyond the vehicle-goal box)")
      .bind("guidance_max_extent", &P::explorer, guide, &G::max_extent).range(1, 1000).in("m").describe("largest side of the cost-to-go grid")
      .bind("heading_lookahead", &P::explorer, &E::heading_lookahead).range(0, 10).in("s").describe("heading output: the planned velocity this far ahead")
      .bind("heading_min_speed", &P::explorer, &E::heading_min_speed).range(0, 10).in("m/s").describe("heading output: slower than this, look toward the chosen candidate (or scan when there is none)")
      .bind("scan_step_deg", &P::explorer, &E::scan_step).scaled(kPi, 180.0).range(0, 180).in("deg").describe("heading output: turn per re-plan while nothing in view is free to go to")
      .bind("guidance_clearance", &P::explorer, guide, &G::clearance).range(0, 10).in("m").describe("cost-to-go steps closer than this to an observed obstacle cost more (the guide keeps to the middle of corridors and doors); 0 = plain shortest paths")
      .bind("guidance_clearance_weight", &P::explorer, guide, &G::clearance_weight).range(0, 100).describe("extra cost factor of a step at an obstacle, falling linearly to 0 at guidance_clearance")
      .bind("stuck_time", &P::explorer, &E::stuck_time).range(0, 1e4).in("s").describe("stuck detector window (0 = off)")
      .bind("stuck_distance", &P::explorer, &E::stuck_distance).range(0, 100).in("m").describe("stuck when the vehicle stayed this close to where it was stuck_time ago")
      .bind("stuck_gain_scale", &P::explorer, &E::stuck_gain_scale).range(0, 1e6).describe("w_gain multiplier while stuck")
      .bind("w_visited", &P::explorer, sel, &S::w_visited).range(0, 1e6).describe("score penalty, while stuck, for candidates on the recent trail")
      .bind("visited_radius", &P::explorer, sel, &S::visited_radius).range(0.01, 100).in("m").describe("length scale of the visited penalty");
  return set;
}

class LocalExplorerStage final : public Stage {
 public:
  explicit LocalExplorerStage(StageContext& ctx)
      : ctx_(ctx), params_(local_explorer_params().read(ctx.params())), explorer_(params_.options(), ctx.seed()) {
    if (!params_.goal && ctx.port_types().inputs.count(kGoal.name()) == 0)
      throw ParamError("goal", "plan.local_explorer needs a goal: connect the 'goal' input or set the 'goal' parameter");
  }

  void process(Io& io) override {
    auto st = kState(io);
    auto mh = kMap(io);
    if (!st || !mh || !mh->map) return;
    Eigen::Vector3d goal;
    int goal_id = 0;
    if (auto g = kGoal(io)) {
      goal = g->position;
      goal_id = g->id;
    } else if (params_.goal) {
      goal = *params_.goal;
    } else {
      return;  // the goal input has not delivered yet
    }
    if (calls_++ % params_.replan_every != 0) return;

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

    if (r.trajectory) kTrajectory.emit(io, r.trajectory);
    if (r.heading) {
      auto h = io.make<HeadingCommand>();
      h->yaw = *r.heading;
      kHeading.emit(io, std::move(h));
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
    if (params_.explorer.uncertainty_scales > 0) rep->set("uncertain", r.uncertain ? 1 : 0);
    rep->set("score", r.chosen ? r.chosen->score : 0.0);
    rep->set("progress", r.chosen ? r.chosen->progress : 0.0);
    rep->set("gain", r.chosen ? r.chosen->gain : 0.0);
    rep->set("distance_to_goal", (goal - start.position).norm());
    rep->set("replan_ms", ms);
    rep->set("planning_ms", planning_ms_);  // total for this goal, as eval.planning reads it
    kReport.emit(io, std::move(rep));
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
  LocalExplorerParams params_;
  LocalExplorer explorer_;
  std::int64_t calls_ = 0;
  std::optional<int> reached_goal_;
  long counts_[4] = {0, 0, 0, 0};
  int planning_goal_ = -1;
  double planning_ms_ = 0.0;
};

}  // namespace

StageSpec local_explorer_spec() {
  StageSpec s = StageSpec::of<LocalExplorerStage>(
      "plan.local_explorer",
      "Online receding-horizon planner for unknown space (Oleynikova et al. 2018 style): every "
      "replan_every calls it scores intermediate goals in known free space around the vehicle by "
      "progress toward the goal, expected information gain (unobserved space in the view frustum) "
      "and clearance, plans a 3-segment loco trajectory to the best ones in turn and sends the "
      "first that is collision free in the map (unknown = occupied). Fallback: keep the current "
      "trajectory while it stays collision free, else brake to rest (status NoPath).");
  s.inputs = {kState.declare("vehicle state (sim.mav state; a back edge is extrapolated along our last trajectory)"),
              kMap.latched("planning map (map.tsdf)"),
              kGoal.latched("navigation goal (plan.mission); overrides the goal parameter", false)};
  s.outputs = {kTrajectory.declare("t_start = this tick, status Success or NoPath (stop), goal_id of the goal"),
               kHeading.declare("heading to turn to (connect to sim.mav with yaw: command): along the plan when moving, toward the candidate, or turning to look around when nothing in view is free to go to"),
               kReport.declare("per re-plan: status, candidate, n_candidates, attempts, stuck, escape, uncertain (with uncertainty_scales > 0), score, progress, gain, distance_to_goal, replan_ms, planning_ms (total for the goal)")};
  add_params(s, local_explorer_params());
  return s;
}

}  // namespace augplan::explore
