// World parameters of the sim stages; see world_source.hpp.
#include "world_source.hpp"

#include <filesystem>

#include "augplan/resource_cache.hpp"
#include "augplan/sim/layout.hpp"
#include "augplan/sim/mesh_io.hpp"

namespace augplan::sim {
namespace {

bool is_mesh(const std::string& spec) {
  const std::string ext = std::filesystem::path(spec).extension().string();
  return ext == ".obj" || ext == ".ply" || ext == ".OBJ" || ext == ".PLY";
}

GeneratorOptions generator_options(const WorldParams& w) {
  GeneratorOptions o;
  try {
    o.family = world_family_from(*w.generator);
  } catch (const GeneratorError& e) {
    throw ParamError("generator", e.what());
  }
  o.seed = w.seed;
  o.width = w.generator_width;
  o.depth = w.generator_depth;
  o.height = w.generator_height;
  o.door_min = w.door_width[0];
  o.door_max = w.door_width[1];
  o.textureless_rate = w.textureless_rate;
  o.ir_absorbing_rate = w.ir_absorbing_rate;
  o.specular_rate = w.specular_rate;
  o.thin_rate = w.thin_rate;
  o.clutter_density = w.clutter_density;
  return o;
}

}  // namespace

const ParamSet<WorldParams>& world_params() {
  using P = WorldParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("layout", &P::layout)
      .describe("built-in layout (four_rooms, industrial_hall, office_corridor) or a "
                ".yaml/.yml layout or .obj/.ply mesh path (relative to the working folder)")
      .bind("file", &P::file).as_path().describe("layout or mesh file, relative to the pipeline file; overrides 'layout'")
      .bind("seed", &P::seed)
      .describe("world randomisation seed (0 = canonical layout); with 'generator', the generated world's seed")
      .bind("mesh_scale", &P::mesh_scale).range(1e-6, 1e6).describe("scale applied to mesh-file worlds")
      .bind("mesh_shell_half_thickness", &P::mesh_shell_half_thickness).range(0.0, 1.0).in("m")
      .describe("open (not closed) meshes count as solid within this distance of their surface")
      .bind("generator", &P::generator).one_of({"apartment", "office", "house", "hall"})
      .describe("a generated world of this family (docs/worlds.md, 'Generated worlds'); overrides "
                "'file' and 'layout'")
      .bind("generator_width", &P::generator_width).at_least(0.0).in("m")
      .describe("generated footprint along x; 0 = drawn from the family's range")
      .bind("generator_depth", &P::generator_depth).at_least(0.0).in("m")
      .describe("generated footprint along y; 0 = drawn from the family's range")
      .bind("generator_height", &P::generator_height).at_least(0.0).in("m")
      .describe("generated ceiling height; 0 = drawn from the family's range")
      .bind("door_width", &P::door_width).with_length(2).in("m").describe("[min, max] clear width of generated doors")
      .bind("textureless_rate", &P::textureless_rate).range(0, 1)
      .describe("chance that a generated wall segment is plain paint (textureless)")
      .bind("ir_absorbing_rate", &P::ir_absorbing_rate).range(0, 1)
      .describe("chance that a generated piece of furniture is IR-absorbing")
      .bind("specular_rate", &P::specular_rate).range(0, 1)
      .describe("chance that a generated piece of furniture is specular")
      .bind("thin_rate", &P::thin_rate).range(0, 5)
      .describe("expected thin structures (poles, lamps, bars) per generated room (x6 in a hall)")
      .bind("clutter_density", &P::clutter_density).range(0, 10)
      .describe("generated clutter items per 10 m^2 of room floor");
  return set;
}

Scene world_scene(const WorldParams& w) {
  if (w.generator) {
    const GeneratorOptions o = generator_options(w);
    try {
      return generated_scene(o);
    } catch (const GeneratorError& e) {
      throw ParamError(e.option(), e.what());
    }
  }
  const std::string key = w.file ? "file" : "layout";
  const std::string& spec = w.file ? *w.file : w.layout;
  try {
    if (is_mesh(spec)) {
      MeshWorldOptions mo;
      mo.scale = w.mesh_scale;
      mo.shell_half_thickness = w.mesh_shell_half_thickness;
      return mesh_world(spec, w.seed, mo);
    }
    return load_world_scene(spec, w.seed);
  } catch (const LayoutError& e) {
    throw ParamError(key, e.what());
  } catch (const MeshError& e) {
    throw ParamError(key, e.what());
  }
}

std::shared_ptr<const Scene> cached_world_scene(const WorldParams& world, const std::string& key) {
  return ResourceCache::process().shared<Scene>("sim.scene", key,
                                                [&] { return std::make_shared<const Scene>(world_scene(world)); });
}

}  // namespace augplan::sim
