// The world parameters shared by the sim stages that build a world (sim.indoor_world,
// sim.random_viewpoints): a built-in layout, a layout or mesh file, or a generated world.
#pragma once

#include <memory>

#include "augplan/sim/scene.hpp"
#include "augplan/stage.hpp"

namespace augplan::sim {

/// Declares layout, file, seed, mesh_scale, mesh_shell_half_thickness and the generator
/// parameters (generator, generator_width/depth/height, door_width, the material rates,
/// clutter_density) on `spec`.
StageSpec& add_world_params(StageSpec& spec);

/// The scene those parameters describe. Precedence: generator, then file, then layout. Errors
/// are ParamError naming the parameter (a layout's own file:line:column inside the message).
Scene world_scene_from(const Params& p);
/// The same, built once per process and parameters (validation of every grid point of a sweep,
/// every episode): ResourceCache kind "sim.scene".
std::shared_ptr<const Scene> cached_world_scene(const Params& p);

}  // namespace augplan::sim
