// The world parameters shared by the sim stages that build a world (sim.indoor_world,
// sim.random_viewpoints): a built-in layout, a layout or mesh file, or a generated world.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "augplan/param_set.hpp"
#include "augplan/sim/scene.hpp"
#include "augplan/sim/world_generator.hpp"

namespace augplan::sim {

/// Where the world comes from. Precedence: generator, then file, then layout.
struct WorldParams {
  std::string layout = "four_rooms";   // built-in name or a layout/mesh path
  std::optional<std::string> file;     // layout or mesh file
  std::uint64_t seed = 0;              // 0 = canonical layout; the generated world's seed
  double mesh_scale = 1.0;
  double mesh_shell_half_thickness = 0.02;  // m
  std::optional<std::string> generator;     // a world family (apartment, office, house, hall)
  double generator_width = 0.0;             // m; 0 = drawn from the family's range
  double generator_depth = 0.0;
  double generator_height = 0.0;
  std::vector<double> door_width = {GeneratorOptions{}.door_min, GeneratorOptions{}.door_max};  // m
  double textureless_rate = GeneratorOptions{}.textureless_rate;
  double ir_absorbing_rate = GeneratorOptions{}.ir_absorbing_rate;
  double specular_rate = GeneratorOptions{}.specular_rate;
  double thin_rate = GeneratorOptions{}.thin_rate;
  double clutter_density = GeneratorOptions{}.clutter_density;
};

/// layout, file, seed, mesh_scale, mesh_shell_half_thickness and the generator parameters
/// (generator, generator_width/depth/height, door_width, the material rates, clutter_density).
const ParamSet<WorldParams>& world_params();

/// The scene those parameters describe. Errors are ParamError naming the parameter (a
/// layout's own file:line:column inside the message).
Scene world_scene(const WorldParams& world);
/// The same, built once per process and `key` (validation of every grid point of a sweep,
/// every episode): ResourceCache kind "sim.scene". `key` is resource_key() of the stage's
/// parameters, which name everything the world is built from.
std::shared_ptr<const Scene> cached_world_scene(const WorldParams& world, const std::string& key);

}  // namespace augplan::sim
