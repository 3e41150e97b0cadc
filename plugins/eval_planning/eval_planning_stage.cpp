// eval.planning — one Metrics record per planning trial (paper Sec. V-B: success, collisions
// with the map and the ground truth, path length).
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "augplan/atomic_file.hpp"
#include "clearance_grid.hpp"
#include "path_evaluation.hpp"
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"

namespace augplan::eval_planning {
namespace {

constexpr Input<Goal> kGoal{"goal"};
constexpr Input<VehicleState> kStart{"start"};
constexpr Input<Trajectory> kTrajectory{"trajectory"};
constexpr Input<Path> kPath{"path"};
constexpr Input<Metrics> kReport{"report"};
constexpr Input<VehicleState> kState{"state"};
constexpr Input<MapHandle> kMap{"map"};
constexpr Input<WorldHandle> kWorld{"world"};
constexpr Output<Metrics> kMetrics{"metrics"};

bool connected(const PortTypes& t, const auto& port) { return t.inputs.count(port.name()) > 0; }

/// The curve judge's options (defaults: PlanningEvalParams') plus the trial's own.
struct EvalPlanningStageParams : PlanningEvalParams {
  double sample_dt = 0.05;  // s
  std::optional<Eigen::Vector3d> goal;
  std::optional<double> max_time;                 // s
  std::optional<std::vector<double>> time_budget;  // [base s, s per metre of shortest free path]
  bool stop_on_success = true;
  bool map_collision_fails = true;
  std::optional<std::string> trajectory_file;
  void validate() const {
    if (time_budget && max_time) throw ParamError("time_budget", "give either 'max_time' or 'time_budget', not both");
  }
};

const ParamSet<EvalPlanningStageParams>& eval_planning_params() {
  using P = EvalPlanningStageParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("collision_radius", &P::collision_radius).range(0.0, 100.0).in("m")
      .describe("in collision when the distance to an obstacle is <= this")
      .bind("tolerance", &P::goal_tolerance).range(0.0, 1e3).in("m").describe("goal reached within this distance")
      .bind("sample_dt", &P::sample_dt).range(1e-4, 100.0).in("s").describe("trajectory sampling period")
      .bind("check_step", &P::check_step).range(0.0, 10.0).in("m")
      .describe("collision checks along the curve every this; 0 = half the map resolution (0.05 m without a map)")
      .bind("goal", &P::goal).in("m").describe("the final goal (online mode with a goal sequence); default: the goal input")
      .bind("max_time", &P::max_time).range(1e-6, 1e9).in("s")
      .describe("online mode: failure 'timeout' and stop after this much flown (simulated) time")
      .bind("time_budget", &P::time_budget).with_length(2).at_least(0.0)
      .describe("online mode, instead of max_time: [base s, s per m]; max_time = base + per_m * the shortest "
                "collision-free path from start to goal on the ground truth (needs 'world'; recorded as "
                "geodesic_length and time_budget)")
      .bind("stop_on_success", &P::stop_on_success).describe("online mode: stop the run when the goal is reached")
      .bind("map_collision_fails", &P::map_collision_fails)
      .describe("a curve within collision_radius of the map input's obstacles fails ('collision_map'); false: "
                "collision_map and min_clearance_map are only reported (online runs judged against the world, "
                "where the final map holds surfaces added after the vehicle passed)")
      .bind("trajectory_file", &P::trajectory_file).as_output_path()
      .describe("CSV of the judged curves (goal_id,t,x,y,z; t = distance along a bare path), written at the end");
  return set;
}

class EvalPlanningStage final : public Stage {
 public:
  explicit EvalPlanningStage(StageContext& ctx)
      : ctx_(ctx), online_(connected(ctx.port_types(), kState)),
        has_trajectory_(connected(ctx.port_types(), kTrajectory)), params_(eval_planning_params().read(ctx.params())),
        max_time_(params_.max_time) {}

  void process(Io& io) override {
    if (auto m = kMap(io)) map_ = m;
    if (auto w = kWorld(io)) world_ = w;
    if (auto s = kStart(io)) start_ = s->position;
    if (auto g = kGoal(io)) {
      goals_[g->id] = g->position;
      newest_goal_ = g->id;
    }
    if (auto r = kReport(io); r && kReport.fresh(io)) {
      if (auto ms = r->value("planning_ms")) planning_ms_[static_cast<int>(r->value("goal_id").value_or(0))] = *ms;
    }
    auto path = kPath.fresh(io) ? kPath(io) : nullptr;
    if (path) paths_[path->goal_id] = path;
    if (online_) return process_online(io);
    if (auto traj = kTrajectory.fresh(io) ? kTrajectory(io) : nullptr) {
      judge_planned(io, traj->goal_id, traj->status, traj->detail, sample_trajectory(*traj, params_.sample_dt));
    } else if (path && !has_trajectory_) {
      judge_planned(io, path->goal_id, path->status, path->detail, from_path(path->waypoints));
    }
  }

  void finish() override {
    // A path whose trajectory never came (a smoother that emits nothing on failure) is a failed trial.
    for (const auto& [id, path] : paths_)
      if (has_trajectory_ && !online_ && !judged_.count(id))
        ctx_.report(*judge(id, path->status == PlanStatus::Success ? PlanStatus::Failed : path->status,
                           "no trajectory for this path", {}));
    if (online_ && !done_ && !flown_.p.empty()) finish_online(nullptr, "not_reached");
    if (params_.trajectory_file && !csv_.str().empty()) {
      write_file_atomically(*params_.trajectory_file, "goal_id,t,x,y,z\n" + csv_.str());
      ctx_.log().info("wrote {}", *params_.trajectory_file);
    }
  }

 private:
  // --- global planning: judge a planned curve ---
  void judge_planned(Io& io, int goal_id, PlanStatus status, const std::string& detail, const TimedPoints& curve) {
    auto rec = judge(goal_id, status, detail, curve);
    rec->stamp = io.time();
    kMetrics.emit(io, std::move(rec));
  }

  std::shared_ptr<Metrics> judge(int goal_id, PlanStatus status, std::string detail, const TimedPoints& curve) {
    judged_.insert(goal_id);
    auto rec = std::make_shared<Metrics>();
    rec->set("goal_id", goal_id);
    const auto goal = goal_of(goal_id);
    std::string failure = "none";
    if (status != PlanStatus::Success) failure = to_string(status);
    // A planner that never set its status (the default Unknown) did not say it succeeded: the
    // trial fails, with a cause of its own, so that the bug shows in the failure table.
    if (status == PlanStatus::Unknown) {
      failure = "status_not_set";
      if (detail.empty()) detail = "status not set by the planner";
    }
    if (!curve.p.empty() && goal) {
      const Eigen::Vector3d start = start_.value_or(curve.p.front());
      const PlanningEvalResult r = evaluate_curve(curve, start, *goal, map(), world(), params_);
      fill(*rec, r, failure, status == PlanStatus::Success);
      if (has_trajectory_) rec->set("time_s", r.duration);  // a bare path has no time
      append_csv(goal_id, curve);
    } else {
      rec->set("success", 0.0);
      if (goal && start_) rec->set("straight_line", (*goal - *start_).norm());
      if (failure == "none") failure = goal ? "empty" : "no_goal";
      rec->label("failure", failure);
    }
    add_plan_info(*rec, goal_id);
    // fill() above already labelled the judged curve's failure (collision_world, not_reached, ...).
    rec->label("mode", has_trajectory_ ? "trajectory" : "path").label("status", to_string(status));
    if (!detail.empty()) rec->label("detail", detail);
    log(*rec);
    return rec;
  }

  // --- online: accumulate the flown states ---
  void process_online(Io& io) {
    if (done_) return;
    auto s = kState(io);
    if (!s || s == last_state_) return;  // a back edge holds the same packet over several ticks
    last_state_ = s;
    if (flown_.p.empty()) t0_ = s->stamp;
    flown_.t.push_back(s->stamp - t0_);
    flown_.p.push_back(s->position);
    track_closest(s->position);
    const auto goal = goal_of(newest_goal_);
    if (params_.time_budget && !max_time_ && goal) set_budget(s->position, *goal);
    if (goal && (s->position - *goal).norm() <= params_.goal_tolerance) {
      finish_online(&io, "none");
      if (params_.stop_on_success) io.request_stop("goal reached");
    } else if (max_time_ && flown_.t.back() >= *max_time_) {
      finish_online(&io, "timeout");
      io.request_stop("planning trial timed out");
    }
  }

  /// The flown state nearest the world so far, with what the map of that tick said there: was a
  /// surface the vehicle came close to in the map when it passed (not only in the final map)?
  void track_closest(const Eigen::Vector3d& p) {
    const WorldModel* w = world();
    if (!w) return;
    const double d = w->signed_distance(p);
    if (passing_ && !(d < passing_->clearance)) return;
    const MapQuery* m = map();
    passing_ = Passing{d, m ? known_map_distance(*m, p) : std::nullopt};
  }

  /// max_time = base + per_metre * (shortest collision-free path start -> goal on the ground
  /// truth at the start's height); without a free path, the straight line stands in for it.
  void set_budget(const Eigen::Vector3d& from, const Eigen::Vector3d& goal) {
    const Eigen::Vector3d start = start_.value_or(from);
    std::optional<double> geo;
    if (const WorldModel* w = world()) {
      ClearanceGridOptions go;
      go.height = start.z();
      go.band = 0.0;
      go.resolution = 0.1;
      geo = ClearanceGrid::from_world(*w, go).geodesic(start.head<2>(), goal.head<2>(), params_.collision_radius);
    }
    if (geo) geodesic_ = *geo;
    else ctx_.log().warn("no collision-free path from start to goal on the ground truth; time budget from the straight line");
    const std::vector<double>& budget = *params_.time_budget;
    max_time_ = budget[0] + budget[1] * geo.value_or((goal - start).norm());
    ctx_.log().info("time budget {:.1f} s ({} {:.2f} m)", *max_time_, geo ? "shortest free path" : "straight line",
                    geo.value_or((goal - start).norm()));
  }

  void finish_online(Io* io, const std::string& failure) {
    done_ = true;
    auto rec = std::make_shared<Metrics>();
    rec->set("goal_id", newest_goal_);
    if (max_time_) rec->set("time_budget", *max_time_);
    if (geodesic_) rec->set("geodesic_length", *geodesic_);
    const auto goal = goal_of(newest_goal_);
    if (!goal) {
      rec->set("success", 0.0).label("mode", "online").label("failure", "no_goal");
    } else {
      const PlanningEvalResult r =
          evaluate_curve(flown_, start_.value_or(flown_.p.front()), *goal, map(), world(), params_);
      fill(*rec, r, failure, failure == "none");
      rec->set("time_s", r.duration);
      if (passing_) {
        rec->set("passing_clearance", passing_->clearance);
        if (passing_->map_distance) rec->set("passing_map_distance", *passing_->map_distance);
      }
      rec->label("mode", "online");
      append_csv(newest_goal_, flown_);
    }
    add_plan_info(*rec, newest_goal_);
    log(*rec);
    if (io) {
      rec->stamp = io->time();
      kMetrics.emit(*io, std::move(rec));
    } else {
      ctx_.report(*rec);
    }
  }

  // --- shared ---
  void fill(Metrics& rec, const PlanningEvalResult& r, std::string failure, bool plan_ok) const {
    if (failure == "none") {
      if (!r.reached) failure = "not_reached";
      else if (r.collision_world.value_or(false)) failure = "collision_world";
      else if (params_.map_collision_fails && r.collision_map.value_or(false)) failure = "collision_map";
    }
    rec.set("success", plan_ok && r.success(params_.map_collision_fails) ? 1.0 : 0.0)
        .set("reached", r.reached ? 1.0 : 0.0)
        .set("final_distance", r.final_distance);
    if (r.collision_map) rec.set("collision_map", *r.collision_map ? 1.0 : 0.0);
    if (r.min_clearance_map && std::isfinite(*r.min_clearance_map)) rec.set("min_clearance_map", *r.min_clearance_map);
    if (r.collision_world) rec.set("collision_world", *r.collision_world ? 1.0 : 0.0);
    if (r.min_clearance_world) rec.set("min_clearance_world", *r.min_clearance_world);
    if (const auto& c = r.closest_world) {
      rec.set("closest_x", c->point.x()).set("closest_y", c->point.y()).set("closest_z", c->point.z())
          .set("closest_t", c->t).label("closest_material", to_string(c->material));
      if (c->map_distance) rec.set("closest_map_distance", *c->map_distance);
    }
    rec.set("path_length", r.path_length).set("straight_line", r.straight_line).set("relative_length", r.relative_length);
    rec.label("failure", failure);
  }

  void add_plan_info(Metrics& rec, int goal_id) const {
    if (auto it = paths_.find(goal_id); it != paths_.end()) {
      rec.set("rrt_path_length", it->second->length()).label("rrt_status", to_string(it->second->status));
    }
    if (auto it = planning_ms_.find(goal_id); it != planning_ms_.end()) rec.set("planning_ms", it->second);
  }

  std::optional<Eigen::Vector3d> goal_of(int id) const {
    if (params_.goal) return params_.goal;
    if (auto it = goals_.find(id); it != goals_.end()) return it->second;
    return std::nullopt;
  }
  const MapQuery* map() const { return map_ && map_->map ? map_->map.get() : nullptr; }
  const WorldModel* world() const { return world_ && world_->world ? world_->world.get() : nullptr; }

  void append_csv(int goal_id, const TimedPoints& c) {
    if (!params_.trajectory_file) return;
    char buf[160];
    for (std::size_t i = 0; i < c.p.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%d,%.6f,%.6f,%.6f,%.6f\n", goal_id, c.t[i], c.p[i].x(), c.p[i].y(), c.p[i].z());
      csv_ << buf;
    }
  }

  void log(const Metrics& rec) const {
    std::string failure;
    for (const auto& [k, v] : rec.labels)
      if (k == "failure") failure = v;
    ctx_.log().info("goal {}: success {}, failure {}, length {:.2f} m (x{:.2f} the straight line)",
                    rec.value("goal_id").value_or(0), rec.value("success").value_or(0), failure,
                    rec.value("path_length").value_or(0), rec.value("relative_length").value_or(0));
  }

  StageContext& ctx_;
  bool online_, has_trajectory_;
  EvalPlanningStageParams params_;
  std::optional<double> max_time_;  // params_.max_time, or set from params_.time_budget online
  std::optional<double> geodesic_;
  std::optional<Eigen::Vector3d> start_;
  std::shared_ptr<const MapHandle> map_;
  std::shared_ptr<const WorldHandle> world_;
  std::map<int, Eigen::Vector3d> goals_;
  int newest_goal_ = 0;
  std::map<int, std::shared_ptr<const Path>> paths_;
  std::map<int, double> planning_ms_;
  std::set<int> judged_;
  // online
  std::shared_ptr<const VehicleState> last_state_;
  TimedPoints flown_;
  struct Passing {
    double clearance;                   // m, true clearance of the flown state nearest the world
    std::optional<double> map_distance;  // m, the distance the map of that tick had there
  };
  std::optional<Passing> passing_;
  double t0_ = 0.0;
  bool done_ = false;
  std::ostringstream csv_;
};

}  // namespace

StageSpec eval_planning_spec() {
  StageSpec s = StageSpec::of<EvalPlanningStage>(
      "eval.planning",
      "Judges planning trials (Fehr, Taubner et al., Sec. V-B): success = goal reached (within "
      "'tolerance') without collision against the map (unknown counts as collision) or the "
      "ground-truth world at collision_radius; path length absolute and relative to the straight "
      "start-goal line; time. Global mode (no 'state'): each Trajectory (sampled every sample_dt) or, "
      "without a trajectory input, each Path is one trial; one whose status its planner left Unknown "
      "fails with failure 'status_not_set'. Online mode ('state' connected): the flown "
      "states are accumulated until the goal is reached (then, with stop_on_success, the run stops) or "
      "max_time passes (failure 'timeout', the run stops); the flight is judged against the newest map. "
      "One Metrics record per trial; the judged curves go to trajectory_file (CSV goal_id,t,x,y,z).");
  s.inputs = {kGoal.latched("the trial's goal (by goal_id); overridden by the 'goal' parameter", false),
              kStart.latched("start of the straight-line reference (else the first point)", false),
              kTrajectory.optional("global mode: a planned trajectory per trial"),
              kPath.optional("the planner's path: judged when no trajectory input; else its length is reported"),
              kReport.optional("the planner's report (planning_ms per goal_id)"),
              kState.optional("online mode: the flown vehicle state"),
              kMap.latched("the current map (collision_map)", false),
              kWorld.latched("ground truth (collision_world, min_clearance_world)", false)};
  s.outputs = {kMetrics.declare(
      "success, reached, collisions, clearances, path_length, relative_length, time_s; closest_x/y/z, closest_t, "
      "closest_material (label), closest_map_distance: where the curve came nearest the world, the material of that "
      "surface and the final map's distance there; online: passing_clearance, passing_map_distance: the flown state "
      "(a tick) nearest the world and the distance the map had there at that tick")};
  add_params(s, eval_planning_params());
  return s.checked_by([](const Params& params, PortTypes& t) {
    const EvalPlanningStageParams p = eval_planning_params().read(params);
    const bool online = connected(t, kState);
    if (!online && !connected(t, kTrajectory) && !connected(t, kPath))
      throw std::invalid_argument("eval.planning needs 'trajectory', 'path' or 'state' connected");
    if (!connected(t, kGoal) && !p.goal)
      throw ParamError("goal", "eval.planning needs the goal: connect input 'goal' or set parameter 'goal'");
    if (p.max_time && !online) throw ParamError("max_time", "'max_time' needs input 'state' (online mode)");
    if (p.time_budget) {
      if (!online) throw ParamError("time_budget", "'time_budget' needs input 'state' (online mode)");
      if (!connected(t, kWorld)) throw ParamError("time_budget", "'time_budget' needs input 'world' (the ground truth)");
    }
  });
}

}  // namespace augplan::eval_planning
