// map.octomap_load — reads a .bt/.ot file and emits it once as a MapHandle.
#include <octomap/OcTree.h>
#include <spdlog/spdlog.h>

#include <optional>
#include <string>
#include <vector>

#include "augplan/maps_octomap/octomap_io.hpp"
#include "augplan/maps_octomap/octomap_mapper.hpp"
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/resource_cache.hpp"
#include "octomap_stages.hpp"

namespace augplan::maps_octomap {
namespace {

constexpr Output<MapHandle> kMap{"map"};

struct OctomapLoadParams {
  std::string file;
  bool edt = true;
  double max_distance = 2.0;
  bool unknown_is_occupied = true;
  // min < max is checked in load_snapshot(), only when the distance field is computed.
  std::optional<std::vector<double>> edt_bounds;  // [xmin, ymin, zmin, xmax, ymax, zmax]
};

const ParamSet<OctomapLoadParams>& octomap_load_params() {
  using P = OctomapLoadParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("file", &P::file).as_path().describe("OctoMap file (.bt or .ot; the header decides)")
      .bind("edt", &P::edt).describe("compute the distance field")
      .bind("max_distance", &P::max_distance).range(1e-3, 100.0).in("m").describe("distance-field clamp")
      .bind("unknown_is_occupied", &P::unknown_is_occupied).describe("distance field treats unknown voxels as obstacles")
      .bind("edt_bounds", &P::edt_bounds).with_length(6).in("m")
      .describe("answer distances only inside this box [xmin, ymin, zmin, xmax, ymax, zmax]; default: the whole tree");
  return set;
}

std::shared_ptr<const OctomapSnapshot> load_snapshot(const OctomapLoadParams& p, spdlog::logger& log) {
  const std::string& path = p.file;
  std::shared_ptr<octomap::OcTree> tree;
  try {
    tree = load_octomap(path);
  } catch (const OctomapFileError& e) {
    throw ParamError("file", e.what());
  }
  std::shared_ptr<const DistanceField> field;
  if (p.edt && tree->size() > 0) {
    std::optional<Eigen::AlignedBox3d> box;
    if (p.edt_bounds) {
      const auto& v = *p.edt_bounds;
      box = Eigen::AlignedBox3d(Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(v[3], v[4], v[5]));
      if (box->isEmpty()) throw ParamError("edt_bounds", "expected [xmin, ymin, zmin, xmax, ymax, zmax] with min < max");
    }
    try {
      field = compute_distance_field(*tree, p.max_distance, p.unknown_is_occupied, box);
    } catch (const std::invalid_argument& e) {
      // The file's resolution sizes the field: name it (and the resolution).
      throw ParamError("file", fmt::format("{} (resolution {} m): {}", path, tree->getResolution(), e.what()));
    }
  }
  log.info("loaded {}: {} nodes, resolution {} m{}", path, tree->size(), tree->getResolution(),
           field ? "" : " (no distance field)");
  return std::make_shared<const OctomapSnapshot>(std::move(tree), std::move(field));
}

class OctomapLoad final : public Stage {
 public:
  // Loaded (and its distance field computed) once per process and file version: the episodes
  // of `augplan run --episodes` share it.
  explicit OctomapLoad(StageContext& ctx)
      : map_(ResourceCache::process().shared<OctomapSnapshot>(
            "map.octomap_load", resource_key(ctx.params()),
            [&] { return load_snapshot(octomap_load_params().read(ctx.params()), ctx.log()); })) {}

  void process(Io& io) override {
    auto msg = io.make<MapHandle>();
    msg->map = map_;
    kMap.emit(io, std::move(msg));
    io.end_of_stream();
  }

 private:
  std::shared_ptr<const OctomapSnapshot> map_;
};

}  // namespace

StageSpec map_octomap_load_spec() {
  StageSpec s = StageSpec::of<OctomapLoad>(
      "map.octomap_load",
      "Reads an OctoMap .bt (binary, max likelihood) or .ot (full) file of an OcTree, computes "
      "its distance field, and emits it once (tick 0) as a MapHandle (backend "
      "'octomap'), then ends. The file header is checked when the pipeline is validated.");
  s.outputs = {kMap.declare("the loaded map (emitted once)")};
  add_params(s, octomap_load_params());
  s.checked_by([](const Params& p, PortTypes&) {
    const std::string file = octomap_load_params().read(p).file;
    try {
      read_octomap_header(file);
    } catch (const OctomapFileError& e) {
      throw ParamError("file", e.what());
    }
  });
  return s;
}

}  // namespace augplan::maps_octomap
