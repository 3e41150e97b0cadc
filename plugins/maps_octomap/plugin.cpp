// augplan_maps_octomap: OctoMap occupancy maps with an incremental distance field.
#include "augplan/plugin.hpp"
#include "src/octomap_stages.hpp"

AUGPLAN_PLUGIN("augplan_maps_octomap", "0.1.0") {
  registry.add(augplan::maps_octomap::map_octomap_spec());
  registry.add(augplan::maps_octomap::map_octomap_load_spec());
}
