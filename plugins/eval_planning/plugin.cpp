// augplan_eval_planning: planning trials — their definition (plan.mission) and their judging
// (eval.planning).
#include "augplan/plugin.hpp"

namespace augplan::evalplan {
StageSpec mission_spec();
StageSpec eval_planning_spec();
}  // namespace augplan::evalplan

AUGPLAN_PLUGIN("augplan_eval_planning", "0.1.0") {
  registry.add(augplan::evalplan::mission_spec());
  registry.add(augplan::evalplan::eval_planning_spec());
}
