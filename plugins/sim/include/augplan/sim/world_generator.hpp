// augplan sim — procedural indoor worlds: layouts generated from (family, seed, size).
//
// A generated world is an ordinary layout (docs/worlds.md): the generator writes layout YAML,
// which the layout parser turns into a Scene, so there is no second world format and every
// generated world can be saved and edited as a file. The floor plan (rooms and openings) comes
// with it, for tests and for spreading missions over rooms. Deterministic: the same options
// give the same text on every machine (augplan::Rng, fixed-precision output).
//
// World frame: z up, the footprint is [0, width] x [0, depth], the floor at z = 0. Metres.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "augplan/sim/scene.hpp"

namespace augplan::sim {

enum class WorldFamily {
  Apartment,  // rooms off a corridor, a living room across one end, varied room sizes
  Office,     // one or two long corridors with many offices; two corridors form a loop
  House,      // irregular rooms from a recursive split, L-shaped spaces, wide openings
  Hall,       // warehouse: columns, rack rows, a mezzanine with a ladder, crates, pipes
};
const char* to_string(WorldFamily f);
/// "apartment", "office", "house", "hall"; throws GeneratorError otherwise.
WorldFamily world_family_from(std::string_view name);
std::vector<std::string> world_family_names();

/// Bad generator options: what() is "<option>: <what is wrong and what was expected>", the
/// option named as the sim.indoor_world parameter that sets it.
class GeneratorError : public std::invalid_argument {
 public:
  GeneratorError(const std::string& option, const std::string& what)
      : std::invalid_argument(option + ": " + what), option_(option) {}
  const std::string& option() const { return option_; }

 private:
  std::string option_;
};

struct GeneratorOptions {
  WorldFamily family = WorldFamily::Apartment;
  std::uint64_t seed = 1;
  /// Footprint and ceiling height (m); 0 = drawn from the family's range (docs/worlds.md).
  double width = 0.0;
  double depth = 0.0;
  double height = 0.0;
  /// Door widths are drawn uniformly from [door_min, door_max] (m).
  double door_min = 0.9;
  double door_max = 1.5;
  /// Material mix: the chance that a wall segment is textureless paint, and that a piece of
  /// furniture is IR-absorbing or specular; thin_rate = expected thin structures (poles, bars,
  /// lamps, ladders) per room.
  double textureless_rate = 0.4;
  double ir_absorbing_rate = 0.08;
  double specular_rate = 0.06;
  double thin_rate = 0.6;
  /// Random clutter items per 10 m^2 of room floor.
  double clutter_density = 1.0;
};

/// Throws GeneratorError for out-of-range options (sizes outside the family's limits, door
/// widths outside [0.8, 3], rates outside [0, 1], ...).
void validate(const GeneratorOptions& options);

/// One room of the floor plan: its interior box (between wall centre lines) and its role.
struct PlanRoom {
  std::string kind;  // "corridor", "bedroom", "office", "aisle", ...
  Eigen::AlignedBox2d box;
};
/// An opening between two rooms: centre on the shared wall, clear width, and the rooms.
struct PlanOpening {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double width = 0.0;
  double top = 2.1;  // m above the floor
  int room_a = -1, room_b = -1;
  bool wide = false;  // a wide opening rather than a door
};

struct GeneratedWorld {
  std::string name;   // e.g. "office_17"
  std::string layout; // the layout YAML (parse_layout input)
  Eigen::AlignedBox2d footprint;
  double height = 0.0;
  std::vector<PlanRoom> rooms;
  std::vector<PlanOpening> openings;
};

/// The floor plan and layout text of a world. Throws GeneratorError.
GeneratedWorld generate_world(const GeneratorOptions& options);

/// The Scene of a generated world: parse_layout(generate_world(o).layout, ..., o.seed).
Scene generated_scene(const GeneratorOptions& options);

}  // namespace augplan::sim
