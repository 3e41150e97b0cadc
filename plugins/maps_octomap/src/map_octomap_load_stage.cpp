// map.octomap_load — reads a .bt/.ot file and emits it once as a MapHandle.
#include <octomap/OcTree.h>
#include <spdlog/spdlog.h>

#include "augplan/maps_octomap/octomap_io.hpp"
#include "augplan/maps_octomap/octomap_mapper.hpp"
#include "augplan/messages.hpp"
#include "augplan/resource_cache.hpp"
#include "octomap_stages.hpp"

namespace augplan::octo {
namespace {

std::shared_ptr<const OctomapSnapshot> load_snapshot(const Params& p, spdlog::logger& log) {
  const std::string& path = p.str("file");
  std::shared_ptr<octomap::OcTree> tree;
  try {
    tree = load_octomap(path);
  } catch (const OctomapFileError& e) {
    throw ParamError("file", e.what());
  }
  std::shared_ptr<const DistanceGrid> grid;
  if (p.boolean("edt") && tree->size() > 0) {
    Eigen::AlignedBox3d box;
    if (p.has("edt_bounds")) {
      const auto& v = p.get<std::vector<double>>("edt_bounds");
      box = Eigen::AlignedBox3d(Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(v[3], v[4], v[5]));
      if (box.isEmpty()) throw ParamError("edt_bounds", "expected [xmin, ymin, zmin, xmax, ymax, zmax] with min < max");
    } else {
      double x0, y0, z0, x1, y1, z1;
      tree->getMetricMin(x0, y0, z0);
      tree->getMetricMax(x1, y1, z1);
      const double m = p.real("edt_margin");
      box = Eigen::AlignedBox3d(Eigen::Vector3d(x0 - m, y0 - m, z0 - m), Eigen::Vector3d(x1 + m, y1 + m, z1 + m));
    }
    try {
      grid = compute_distance_grid(*tree, box, p.real("max_distance"), p.boolean("unknown_is_occupied"));
    } catch (const std::invalid_argument& e) {
      // The file's resolution sizes the grid: name it (and the resolution) in either case.
      throw ParamError(p.has("edt_bounds") ? "edt_bounds" : "file",
                       fmt::format("{} (resolution {} m): {}", path, tree->getResolution(), e.what()));
    }
  }
  log.info("loaded {}: {} nodes, resolution {} m{}", path, tree->size(), tree->getResolution(),
           grid ? "" : " (no distance field)");
  return std::make_shared<const OctomapSnapshot>(std::move(tree), std::move(grid));
}

class OctomapLoad final : public Stage {
 public:
  // Loaded (and its distance field computed) once per process and file version: the episodes
  // of `augplan run --episodes` share it.
  explicit OctomapLoad(StageContext& ctx)
      : map_(ResourceCache::process().shared<OctomapSnapshot>(
            "map.octomap_load", resource_key(ctx.params()), [&] { return load_snapshot(ctx.params(), ctx.log()); })) {}

  void process(Io& io) override {
    auto msg = io.make<MapHandle>();
    msg->map = map_;
    io.emit<MapHandle>("map", std::move(msg));
    io.end_of_stream();
  }

 private:
  std::shared_ptr<const OctomapSnapshot> map_;
};

}  // namespace

StageSpec map_octomap_load_spec() {
  return StageSpec::of<OctomapLoad>(
             "map.octomap_load",
             "Reads an OctoMap .bt (binary, max likelihood) or .ot (full) file of an OcTree, computes "
             "its DynamicEDT3D distance field, and emits it once (tick 0) as a MapHandle (backend "
             "'octomap'), then ends. The file header is checked when the pipeline is validated.")
      .output<MapHandle>("map", "the loaded map (emitted once)")
      .param(ParamSpec::path("file").describe("OctoMap file (.bt or .ot; the header decides)"))
      .param(ParamSpec::boolean("edt", true).describe("compute the distance field"))
      .param(ParamSpec::real("max_distance", 2.0).range(1e-3, 100.0).in("m").describe("distance-field clamp"))
      .param(ParamSpec::boolean("unknown_is_occupied", true).describe("distance field treats unknown voxels as obstacles"))
      .param(ParamSpec::reals("edt_bounds", {}).make_optional().with_length(6).in("m").describe(
          "distance-field box [xmin, ymin, zmin, xmax, ymax, zmax]; default: the tree's bounds plus edt_margin"))
      .param(ParamSpec::real("edt_margin", 0.5).range(0.0, 100.0).in("m").describe("margin around the tree's bounds"))
      .checked_by([](const Params& p, PortTypes&) {
        try {
          read_octomap_header(p.str("file"));
        } catch (const OctomapFileError& e) {
          throw ParamError("file", e.what());
        }
      });
}

}  // namespace augplan::octo
