// augplan_trajectory: polynomial trajectory planners (plan.richter, plan.loco).
#include "augplan/plugin.hpp"

namespace augplan::trajectory {
StageSpec richter_spec();
StageSpec loco_spec();
}  // namespace augplan::trajectory

AUGPLAN_PLUGIN("augplan_trajectory", "0.1.0") {
  registry.add(augplan::trajectory::richter_spec());
  registry.add(augplan::trajectory::loco_spec());
}
