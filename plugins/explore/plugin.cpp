// augplan_explore: online planning in unknown space.
#include "augplan/plugin.hpp"

namespace augplan::explore {
StageSpec local_explorer_spec();
}

AUGPLAN_PLUGIN("augplan_explore", "0.1.0") { registry.add(augplan::explore::local_explorer_spec()); }
