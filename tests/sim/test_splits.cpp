// Held-out discipline: the train / validation / test seeds of generated worlds are disjoint, and
// the study sweeps over generated worlds report test seeds only.
#include <catch2/catch.hpp>

#include <filesystem>

#include "augplan/runtime/config_node.hpp"

using namespace augplan;

namespace {

std::pair<long, long> range_of(const ConfigNode& root, const char* key) {
  const ConfigNode* n = root.find(key);
  REQUIRE(n);
  REQUIRE(n->is_sequence());
  REQUIRE(n->items().size() == 2);
  return {std::stol(n->items()[0].text()), std::stol(n->items()[1].text())};
}

}  // namespace

TEST_CASE("seed splits are disjoint and the generated-world sweeps use test seeds", "[sim][splits]") {
  const std::filesystem::path src = AUGPLAN_SOURCE_DIR;
  const ConfigNode splits = load_yaml_file(src / "configs/splits.yaml");
  const auto train = range_of(splits, "train"), val = range_of(splits, "validation"), test = range_of(splits, "test");
  for (const auto& r : {train, val, test}) CHECK(r.first <= r.second);
  CHECK(train.second < val.first);
  CHECK(val.second < test.first);
  int sweeps = 0;
  for (const auto& e : std::filesystem::directory_iterator(src / "sweeps")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("online_generated", 0) != 0 && name.rfind("backends_online_generated", 0) != 0) continue;
    // The validation sweep is the tuning set; every other generated-world sweep reports.
    const bool tuning = name.find("validation") != std::string::npos;
    const auto allowed = tuning ? val : test;
    ++sweeps;
    const ConfigNode s = load_yaml_file(e.path());
    const ConfigNode* grid = s.find("grid");
    REQUIRE(grid);
    const ConfigNode* worlds = grid->find("vars.world");
    REQUIRE(worlds);
    for (const auto& w : worlds->items()) {
      INFO(e.path().filename().string() << ": world " << w.text());
      const long seed = std::stol(w.text());
      CHECK(seed >= allowed.first);
      CHECK(seed <= allowed.second);
    }
  }
  CHECK(sweeps >= 6);
}
