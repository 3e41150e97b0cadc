// World parameters of the sim stages; see world_source.hpp.
#include "world_source.hpp"

#include <filesystem>

#include "augplan/resource_cache.hpp"
#include "augplan/sim/layout.hpp"
#include "augplan/sim/mesh_io.hpp"
#include "augplan/sim/world_generator.hpp"

namespace augplan::sim {
namespace {

bool is_mesh(const std::string& spec) {
  const std::string ext = std::filesystem::path(spec).extension().string();
  return ext == ".obj" || ext == ".ply" || ext == ".OBJ" || ext == ".PLY";
}

GeneratorOptions generator_options(const Params& p) {
  GeneratorOptions o;
  try {
    o.family = world_family_from(p.str("generator"));
  } catch (const GeneratorError& e) {
    throw ParamError("generator", e.what());
  }
  o.seed = static_cast<std::uint64_t>(p.integer("seed"));
  o.width = p.real("generator_width");
  o.depth = p.real("generator_depth");
  o.height = p.real("generator_height");
  const auto& door = p.get<std::vector<double>>("door_width");
  o.door_min = door[0];
  o.door_max = door[1];
  o.textureless_rate = p.real("textureless_rate");
  o.ir_absorbing_rate = p.real("ir_absorbing_rate");
  o.specular_rate = p.real("specular_rate");
  o.thin_rate = p.real("thin_rate");
  o.clutter_density = p.real("clutter_density");
  return o;
}

}  // namespace

StageSpec& add_world_params(StageSpec& spec) {
  const GeneratorOptions d;
  return spec
      .param(ParamSpec::string("layout", "four_rooms")
                 .describe("built-in layout (four_rooms, industrial_hall, office_corridor) or a "
                           ".yaml/.yml layout or .obj/.ply mesh path (relative to the working folder)"))
      .param(ParamSpec::path("file").make_optional().describe(
          "layout or mesh file, relative to the pipeline file; overrides 'layout'"))
      .param(ParamSpec::integer("seed", 0).at_least(0).describe(
          "world randomisation seed (0 = canonical layout); with 'generator', the generated world's seed"))
      .param(ParamSpec::real("mesh_scale", 1.0).range(1e-6, 1e6).describe("scale applied to mesh-file worlds"))
      .param(ParamSpec::real("mesh_shell_half_thickness", 0.02)
                 .range(0.0, 1.0)
                 .in("m")
                 .describe("open (not closed) meshes count as solid within this distance of their surface"))
      .param(ParamSpec::string("generator", "")
                 .make_optional()
                 .one_of({"apartment", "office", "house", "hall"})
                 .describe("a generated world of this family (docs/worlds.md, 'Generated worlds'); overrides "
                           "'file' and 'layout'"))
      .param(ParamSpec::real("generator_width", 0.0).at_least(0.0).in("m").describe(
          "generated footprint along x; 0 = drawn from the family's range"))
      .param(ParamSpec::real("generator_depth", 0.0).at_least(0.0).in("m").describe(
          "generated footprint along y; 0 = drawn from the family's range"))
      .param(ParamSpec::real("generator_height", 0.0).at_least(0.0).in("m").describe(
          "generated ceiling height; 0 = drawn from the family's range"))
      .param(ParamSpec::reals("door_width", {d.door_min, d.door_max}).with_length(2).in("m").describe(
          "[min, max] clear width of generated doors"))
      .param(ParamSpec::real("textureless_rate", d.textureless_rate).range(0, 1).describe(
          "chance that a generated wall segment is plain paint (textureless)"))
      .param(ParamSpec::real("ir_absorbing_rate", d.ir_absorbing_rate).range(0, 1).describe(
          "chance that a generated piece of furniture is IR-absorbing"))
      .param(ParamSpec::real("specular_rate", d.specular_rate).range(0, 1).describe(
          "chance that a generated piece of furniture is specular"))
      .param(ParamSpec::real("thin_rate", d.thin_rate).range(0, 5).describe(
          "expected thin structures (poles, lamps, bars) per generated room (x6 in a hall)"))
      .param(ParamSpec::real("clutter_density", d.clutter_density).range(0, 10).describe(
          "generated clutter items per 10 m^2 of room floor"));
}

Scene world_scene_from(const Params& p) {
  if (p.has("generator")) {
    const GeneratorOptions o = generator_options(p);
    try {
      return generated_scene(o);
    } catch (const GeneratorError& e) {
      throw ParamError(e.option(), e.what());
    }
  }
  const std::string key = p.has("file") ? "file" : "layout";
  const std::string spec = p.str(key);
  const auto seed = static_cast<std::uint64_t>(p.integer("seed"));
  try {
    if (is_mesh(spec)) {
      MeshWorldOptions mo;
      mo.scale = p.real("mesh_scale");
      mo.shell_half_thickness = p.real("mesh_shell_half_thickness");
      return mesh_world(spec, seed, mo);
    }
    return load_world_scene(spec, seed);
  } catch (const LayoutError& e) {
    throw ParamError(key, e.what());
  } catch (const MeshError& e) {
    throw ParamError(key, e.what());
  }
}

std::shared_ptr<const Scene> cached_world_scene(const Params& p) {
  return ResourceCache::process().shared<Scene>("sim.scene", resource_key(p),
                                                [&] { return std::make_shared<const Scene>(world_scene_from(p)); });
}

}  // namespace augplan::sim
