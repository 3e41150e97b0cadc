// sim.indoor_world — builds a world once and hands it to every consumer.
#include <spdlog/logger.h>

#include "augplan/messages.hpp"
#include "augplan/ports.hpp"
#include "augplan/resource_cache.hpp"
#include "augplan/sim/layout.hpp"
#include "augplan/sim/mesh_io.hpp"
#include "augplan/sim/sim_world.hpp"
#include "sim_stages.hpp"
#include "world_source.hpp"

namespace augplan::sim {
namespace {

constexpr Output<WorldHandle> kWorld{"world"};

class IndoorWorld final : public Stage {
 public:
  explicit IndoorWorld(StageContext& ctx) {
    const WorldParams params = world_params().read(ctx.params());
    const std::string key = resource_key(ctx.params());
    // Built once per process and parameters (the episodes of `augplan run --episodes` share it;
    // the world depends on its own `seed` parameter, never on the run's seed).
    world_ = ResourceCache::process().shared<SimWorld>("sim.indoor_world", key, [&] {
      return std::make_shared<const SimWorld>(Scene(*cached_world_scene(params, key)));
    });
    const auto b = world_->bounds();
    ctx.log().info("world '{}': {} objects, bounds [{:.2f} {:.2f} {:.2f}] - [{:.2f} {:.2f} {:.2f}]",
                   world_->name(), world_->scene().objects.size(), b.min().x(), b.min().y(), b.min().z(),
                   b.max().x(), b.max().y(), b.max().z());
  }

  void process(Io& io) override {
    auto msg = io.make<WorldHandle>();
    msg->world = world_;
    kWorld.emit(io, std::move(msg));
    io.end_of_stream();
  }

 private:
  std::shared_ptr<const SimWorld> world_;
};

}  // namespace

StageSpec indoor_world_spec() {
  StageSpec spec = StageSpec::of<IndoorWorld>(
      "sim.indoor_world",
      "Indoor world (ground truth geometry, materials, lights) from a layout, a mesh or the world "
      "generator, and a seed; emits its WorldHandle once at tick 0 and ends. Seed 0 is the canonical "
      "layout; other seeds re-draw placements, appearances, lights and clutter. With 'generator', the "
      "seed picks the generated world. See docs/worlds.md.");
  spec.outputs = {kWorld.declare("the world (emitted once, at tick 0)")};
  add_params(spec, world_params());
  spec.checked_by([](const Params& p, PortTypes&) { (void)cached_world_scene(world_params().read(p), resource_key(p)); });
  return spec;
}

}  // namespace augplan::sim
