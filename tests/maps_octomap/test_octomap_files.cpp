// .bt / .ot files: round trip through save_octomap / load_octomap, and clear errors for bad files.
#include <octomap/OcTree.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "augplan/maps_octomap/octomap_io.hpp"
#include "augplan/maps_octomap/octomap_mapper.hpp"
#include "augplan_test_support.hpp"
#include "box_room.hpp"

using namespace augplan;
using namespace augplan::maps_octomap;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<OctomapMapper> small_map() {
  auto m = std::make_unique<OctomapMapper>(OctomapParams{});
  const box_room::World& w = box_room::world();
  const CameraInfo c = box_room::camera_info(160, 120);
  for (int k = 0; k < 4; ++k) {
    const auto T = box_room::camera_pose(k * 3, 12);
    m->integrate_depth(box_room::render_depth(w, c, T), c, T);
  }
  return m;
}

std::string slurp(const fs::path& p) { return test::read_file(p); }

}  // namespace

TEST_CASE(".bt and .ot files round-trip", "[maps_octomap][files]") {
  const auto dir = test::temp_dir("octomap_files");
  auto m = small_map();
  const auto snap = m->snapshot();
  const std::string bt = (dir / "sub" / "map.bt").string(), ot = (dir / "map.ot").string();
  save_octomap(m->tree(), bt, OctomapFormat::Binary);
  save_octomap(m->tree(), ot, OctomapFormat::Full);
  REQUIRE(fs::exists(bt));
  REQUIRE(fs::exists(ot));
  CHECK_FALSE(fs::exists(bt + ".partial"));

  const OctomapFileInfo hb = read_octomap_header(bt), ho = read_octomap_header(ot);
  CHECK(hb.format == OctomapFormat::Binary);
  CHECK(ho.format == OctomapFormat::Full);
  CHECK(hb.tree_id == "OcTree");
  CHECK(hb.resolution == Approx(0.1));
  CHECK(hb.size == m->num_nodes());

  const auto tb = load_octomap(bt), to = load_octomap(ot);
  CHECK(tb->size() == m->num_nodes());
  CHECK(to->size() == m->num_nodes());
  long n = 0, same_b = 0, same_o = 0, same_logodds = 0, occupied = 0;
  for (auto it = m->tree().begin_leafs(), end = m->tree().end_leafs(); it != end; ++it) {
    const octomap::point3d p = it.getCoordinate();
    ++n;
    occupied += m->tree().isNodeOccupied(*it);
    const auto* nb = tb->search(p);
    const auto* no = to->search(p);
    same_b += nb && tb->isNodeOccupied(nb) == m->tree().isNodeOccupied(*it);
    same_o += no && to->isNodeOccupied(no) == m->tree().isNodeOccupied(*it);
    same_logodds += no && no->getLogOdds() == it->getLogOdds();
  }
  CHECK(n > 5000);
  CHECK(occupied > 500);
  CHECK(same_b == n);  // .bt keeps the max-likelihood state
  CHECK(same_o == n);
  CHECK(same_logodds == n);  // .ot keeps the log-odds

  // The loaded tree as a map: same states, distances from a fresh EDT agree.
  auto shared = std::shared_ptr<octomap::OcTree>(load_octomap(ot));
  const auto field = compute_distance_field(*shared, 2.0, true);
  const OctomapSnapshot loaded(shared, field);
  long probes = 0, state_eq = 0, dist_close = 0, dist_n = 0;
  for (double x = -3.95; x < 4; x += 0.2)
    for (double y = -2.95; y < 3; y += 0.2)
      for (double z = 0.05; z < 3; z += 0.2) {
        const Eigen::Vector3d q(x, y, z);
        ++probes;
        state_eq += loaded.state(q) == snap->state(q);
        const auto a = loaded.distance(q), b = snap->distance(q);
        if (a && b) {
          ++dist_n;
          dist_close += std::abs(a->distance - b->distance) < 0.11;
        }
      }
  CHECK(state_eq == probes);
  CHECK(dist_n > 1000);
  CHECK(dist_close >= 0.98 * dist_n);  // the loaded field covers the whole tree, the mapper's its observations: borders differ
}

TEST_CASE("bad OctoMap files give clear errors", "[maps_octomap][files]") {
  const auto dir = test::temp_dir("octomap_bad");
  auto m = small_map();
  const fs::path bt = dir / "good.bt", ot = dir / "good.ot";
  save_octomap(m->tree(), bt.string(), OctomapFormat::Binary);
  save_octomap(m->tree(), ot.string(), OctomapFormat::Full);
  const std::string bt_text = slurp(bt), ot_text = slurp(ot);

  auto write = [&](const std::string& name, const std::string& content) {
    return test::write_file(dir / name, content).string();
  };
  CHECK_THROWS_AS(load_octomap((dir / "missing.bt").string()), OctomapFileError);
  CHECK_THROWS_WITH(load_octomap((dir / "missing.bt").string()), Contains("missing.bt") && Contains("no such file"));
  CHECK_THROWS_WITH(read_octomap_header(write("empty.bt", "")), Contains("not an OctoMap file"));
  CHECK_THROWS_WITH(read_octomap_header(write("text.bt", "hello world\nsecond line\n")),
                    Contains("first line is 'hello world'") && Contains("# Octomap OcTree binary file"));
  // Header fields.
  auto with = [&](const std::string& from, const std::string& to, const std::string& text) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  CHECK_THROWS_WITH(read_octomap_header(write("color.ot", with("id OcTree", "id ColorOcTree", ot_text))),
                    Contains("'ColorOcTree'") && Contains("only 'OcTree'"));
  CHECK_THROWS_WITH(read_octomap_header(write("res.bt", with("res 0.1", "res -0.1", bt_text))),
                    Contains("positive resolution"));
  CHECK_THROWS_WITH(read_octomap_header(write("nodata.bt", bt_text.substr(0, bt_text.find("data")))),
                    Contains("no 'data' line"));
  // Node data.
  const std::size_t data_bt = read_octomap_header(bt.string()).data_offset;
  const std::size_t data_ot = read_octomap_header(ot.string()).data_offset;
  CHECK_THROWS_WITH(load_octomap(write("cut.bt", bt_text.substr(0, data_bt + (bt_text.size() - data_bt) / 2))),
                    Contains("cut.bt") && Contains("ends early"));
  CHECK_THROWS_WITH(load_octomap(write("cut.ot", ot_text.substr(0, ot_text.size() - 7))), Contains("ends early"));
  CHECK_THROWS_WITH(load_octomap(write("nodes.bt", with("size " + std::to_string(m->num_nodes()), "size 17", bt_text))),
                    Contains("header says 17 nodes"));
  // All-ones child bits would recurse below the maximum depth: rejected, not followed.
  CHECK_THROWS_WITH(load_octomap(write("deep.bt", bt_text.substr(0, data_bt) + std::string(200, '\xff'))),
                    Contains("ends early") || Contains("maximum tree depth"));
  std::string deep_ot = ot_text.substr(0, data_ot);
  for (int i = 0; i < 40; ++i) deep_ot += std::string("\0\0\0\0\x01", 5);
  CHECK_THROWS_WITH(load_octomap(write("deep.ot", deep_ot)), Contains("maximum tree depth"));
  // The intact files still load.
  CHECK(load_octomap(bt.string())->size() == m->num_nodes());
  CHECK(load_octomap(ot.string())->size() == m->num_nodes());
}
