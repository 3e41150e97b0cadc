// augplan_rrt: sampling-based global planning (RRT* via OMPL) on any MapQuery map.
#include "augplan/plugin.hpp"

namespace augplan::rrt {
StageSpec rrt_star_spec();
}

AUGPLAN_PLUGIN("augplan_rrt", "0.1.0") { registry.add(augplan::rrt::rrt_star_spec()); }
