// YAML loading with locations, includes, variables and Hydra-style overrides.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "augplan_test_support.hpp"

using namespace augplan;
namespace fs = std::filesystem;

namespace {
std::string text_at(const ConfigNode& root, const std::vector<std::string>& path) {
  const ConfigNode* n = &root;
  for (const auto& p : path) {
    n = n->find(p);
    REQUIRE(n != nullptr);
  }
  REQUIRE(n->is_scalar());
  return n->text();
}
}  // namespace

TEST_CASE("parse_yaml keeps 1-based locations and quoting", "[config]") {
  const ConfigNode n = parse_yaml("a: 1\nb:\n  c: \"2\"\n  d: [x, y]\n", "mem.yaml");
  REQUIRE(n.is_map());
  CHECK(n.find_entry("b")->key_location.line == 2);
  const ConfigNode* c = n.find("b")->find("c");
  CHECK(c->location().line == 3);
  CHECK(c->location().column == 6);
  CHECK(c->quoted());
  CHECK_FALSE(n.find("a")->quoted());
  CHECK(n.find("b")->find("d")->items().size() == 2);
  CHECK(n.find("b")->find("d")->items()[1].location().column == 10);
}

TEST_CASE("merge_into merges mappings and replaces the rest", "[config]") {
  ConfigNode base = parse_yaml("a: {x: 1, y: 2}\nl: [1, 2]\n", "base.yaml");
  merge_into(base, parse_yaml("a: {y: 3, z: 4}\nl: [9]\n", "over.yaml"));
  CHECK(text_at(base, {"a", "x"}) == "1");
  CHECK(text_at(base, {"a", "y"}) == "3");
  CHECK(text_at(base, {"a", "z"}) == "4");
  CHECK(base.find("l")->items().size() == 1);
  CHECK(base.find("a")->find("y")->location().file == "over.yaml");
}

TEST_CASE("include precedence: includes < including file < overrides", "[config]") {
  const fs::path d = test::temp_dir("include_precedence");
  test::write_file(d / "presets/base.yaml",
                   "clock: {dt: 0.5}\nseed: 1\nstages:\n  counter: {type: test.counter, params: {start: 1, step: 1}}\n");
  test::write_file(d / "presets/later.yaml", "seed: 2\nstages:\n  counter: {params: {step: 5}}\n");
  test::write_file(d / "main.yaml",
                   "include: [presets/base.yaml, presets/later.yaml]\nseed: 3\n"
                   "stages:\n  counter: {params: {start: 7}}\n");
  const ConfigNode root = load_pipeline(d / "main.yaml");
  CHECK(root.find("include") == nullptr);
  CHECK(text_at(root, {"seed"}) == "3");                                   // file beats includes
  CHECK(text_at(root, {"stages", "counter", "params", "step"}) == "5");    // later include wins
  CHECK(text_at(root, {"stages", "counter", "params", "start"}) == "7");
  CHECK(text_at(root, {"clock", "dt"}) == "0.5");
  // Locations still name the file a value came from.
  CHECK(fs::path(root.find("clock")->find("dt")->location().file).filename() == "base.yaml");

  const ConfigNode o = load_pipeline(d / "main.yaml", {"seed=4", "counter.params.start=9", "clock.dt=0.25"});
  CHECK(text_at(o, {"seed"}) == "4");
  CHECK(text_at(o, {"stages", "counter", "params", "start"}) == "9");
  CHECK(text_at(o, {"clock", "dt"}) == "0.25");
  CHECK(o.find("seed")->location().file == "<command line>");
  CHECK(o.find("seed")->location().column == 1);
}

TEST_CASE("variables: ${name}, whole-node lists, env, pipeline_dir, in include paths", "[config]") {
  const fs::path d = test::temp_dir("variables");
  test::write_file(d / "sensors/raw.yaml", "stages:\n  counter: {params: {step: 2}}\n");
  test::write_file(d / "sensors/sparse.yaml", "stages:\n  counter: {params: {step: 3}}\n");
  test::write_file(d / "main.yaml",
                   "vars: {sensor: raw, start: 4, origin: [1, 2, 3], name: room}\n"
                   "include: sensors/${sensor}.yaml\n"
                   "description: \"world ${name}_${start} in ${pipeline_dir} by ${env:AUGPLAN_TEST_USER}\"\n"
                   "stages:\n  counter: {type: test.counter, params: {start: \"${start}\"}}\n"
                   "  p: {type: test.params, params: {name: x, origin: \"${origin}\"}}\n");
  ::setenv("AUGPLAN_TEST_USER", "ci", 1);
  const ConfigNode a = load_pipeline(d / "main.yaml");
  CHECK(text_at(a, {"stages", "counter", "params", "step"}) == "2");
  CHECK(text_at(a, {"stages", "counter", "params", "start"}) == "4");
  CHECK(text_at(a, {"description"}) == "world room_4 in " + fs::absolute(d).string() + " by ci");
  CHECK(a.find("stages")->find("p")->find("params")->find("origin")->items().size() == 3);
  // A variable overridden on the command line also picks the include.
  const ConfigNode b = load_pipeline(d / "main.yaml", {"vars.sensor=sparse"});
  CHECK(text_at(b, {"stages", "counter", "params", "step"}) == "3");
  // A variable that only an included file defines is overridden like the root file's own.
  test::write_file(d / "wrapper.yaml", "include: main.yaml\nvars: {extra: 1}\n");
  const ConfigNode w = load_pipeline(d / "wrapper.yaml", {"vars.start=6"});
  CHECK(text_at(w, {"stages", "counter", "params", "start"}) == "6");
  CHECK_THROWS_WITH(load_pipeline(d / "wrapper.yaml", {"vars.nope=6"}),
                    Catch::Contains("no key 'vars.nope' in the config"));
  // ... and picks the included file's own include (vars.sensor is main.yaml's variable, not the
  // wrapper's: the main job selecting the map backend of the paper pipeline it includes).
  CHECK(text_at(load_pipeline(d / "wrapper.yaml", {}), {"stages", "counter", "params", "step"}) == "2");
  CHECK(text_at(load_pipeline(d / "wrapper.yaml", {"vars.sensor=sparse"}), {"stages", "counter", "params", "step"}) ==
        "3");
  CHECK_THROWS_WITH(load_pipeline(d / "wrapper.yaml", {"vars.sensor=lidar"}),
                    Catch::Contains("include file not found") && Catch::Contains("sensors/lidar.yaml"));
  // The substituted number is a plain number for validation.
  const Graph g = test::build_file(d / "main.yaml");
  CHECK(g.nodes[g.node_index("counter")].params.real("start") == 4.0);
  CHECK(g.nodes[g.node_index("p")].params.get<std::vector<double>>("origin") == std::vector<double>{1, 2, 3});
}

TEST_CASE("override grammar: set, +add, ++add-or-set, ~delete, stage shorthand", "[config]") {
  const fs::path d = test::temp_dir("overrides");
  const fs::path f = test::write_file(d / "p.yaml",
                                      "seed: 1\nstages:\n  counter: {type: test.counter, params: {count: 3}}\n");
  SECTION("parse") {
    const Override o = parse_override("map.params.voxel_size=0.05", 1);
    CHECK(o.op == Override::Op::Set);
    CHECK(o.path == std::vector<std::string>{"stages", "map", "params", "voxel_size"});
    CHECK(o.value.text() == "0.05");
    CHECK(parse_override("+vars.x=[1, 2]", 2).value.items().size() == 2);
    CHECK(parse_override("++seed=5", 3).op == Override::Op::AddOrSet);
    CHECK(parse_override("~counter.params.count", 4).op == Override::Op::Delete);
    CHECK(parse_override("complete.type=complete.nearest", 5).value.text() == "complete.nearest");
    CHECK_THROWS_AS(parse_override("novalue", 6), ConfigError);
    CHECK_THROWS_AS(parse_override("a..b=1", 7), ConfigError);
  }
  SECTION("apply") {
    const ConfigNode r = load_pipeline(f, {"counter.params.start=5", "+vars.size=2", "~counter.params.count"});
    CHECK(text_at(r, {"stages", "counter", "params", "start"}) == "5");
    CHECK(text_at(r, {"vars", "size"}) == "2");
    CHECK(r.find("stages")->find("counter")->find("params")->find("count") == nullptr);
    CHECK(text_at(load_pipeline(f, {"++seed=9"}), {"seed"}) == "9");
    CHECK(text_at(load_pipeline(f, {"++clock.dt=0.2"}), {"clock", "dt"}) == "0.2");
    // A whole new stage can be added with +.
    const ConfigNode added = load_pipeline(f, {"+stages.c2={type: test.counter}"});
    CHECK(text_at(added, {"stages", "c2", "type"}) == "test.counter");
  }
  SECTION("errors") {
    auto first = [&](std::vector<std::string> ov) {
      try {
        load_pipeline(f, ov);
      } catch (const ConfigError& e) {
        return e.diagnostics().front().message;
      }
      return std::string("no error");
    };
    // A misspelt top-level key, not a stage to add (a stage set to 3 would be refused later).
    CHECK(first({"sede=3"}) == "override 'sede=3': unknown top-level key 'sede' (did you mean 'seed'?); a name that "
                               "is not a top-level key is a stage, set to a mapping {type, params, inputs}");
    CHECK(first({"+seed=3"}) == "override '+seed=3': key 'seed' already exists; use '++' to replace it");
    CHECK(first({"~clock.dt"}) == "override '~clock.dt': no key 'clock' in the config");
    CHECK(first({"~seed=2"}) == "override '~seed=2': cannot delete 'seed': its value differs");
    CHECK(first({"counter.type.x=1"}) == "override 'counter.type.x=1': 'stages.counter.type' is a scalar, not a mapping");
    CHECK(first({"seed=[1"}).rfind("override 'seed=[1': malformed YAML", 0) == 0);
  }
}

TEST_CASE("resolved config round-trips through to_yaml", "[config]") {
  const fs::path d = test::temp_dir("to_yaml");
  const fs::path f = test::write_file(d / "p.yaml",
                                      "vars: {n: 4}\nstages:\n  counter: {type: test.counter, params: {count: \"${n}\", start: \"007\"}}\n");
  const std::string yaml = to_yaml(load_pipeline(f));
  const ConfigNode again = parse_yaml(yaml, "again.yaml");
  CHECK(text_at(again, {"stages", "counter", "params", "count"}) == "4");
  CHECK(again.find("stages")->find("counter")->find("params")->find("start")->quoted());
}

TEST_CASE("every problem in a file is reported, not just the first", "[config][validation]") {
  const fs::path d = test::temp_dir("many_errors");
  const fs::path f = test::write_file(
      d / "p.yaml",
      "stages:\n  a: {type: test.params, params: {name: x, count: -1, mode: slow}}\n  b: {type: nope.nope}\n");
  const auto diags = test::diagnostics_of(f);
  REQUIRE(diags.size() == 1);  // unknown type stops before parameters are checked
  CHECK(diags[0].stage == "b");
  const fs::path g = test::write_file(d / "q.yaml",
                                      "stages:\n  a: {type: test.params, params: {name: x, count: -1, mode: slow}}\n");
  const auto d2 = test::diagnostics_of(g);
  REQUIRE(d2.size() == 2);
  CHECK(d2[0].key == "params.count");
  CHECK(d2[1].key == "params.mode");
}

TEST_CASE("parameter conversion: defaults, paths, output paths", "[config]") {
  const fs::path d = test::temp_dir("params");
  test::write_file(d / "data/input.bin", "x");
  const fs::path f = test::write_file(
      d / "p.yaml", "stages:\n  p: {type: test.params, params: {name: n, data: data/input.bin, out: sub/o.bin, tags: [a, c],\n"
                    "      waypoints: [[0, 0, 1], [2, 0.5, 1]]}}\n");
  const Graph g = test::build_file(f, {}, "/tmp/outdir");
  const Params& p = g.nodes[0].params;
  CHECK(p.boolean("enabled"));
  CHECK(p.integer("count") == 3);
  CHECK(p.real("voxel_size") == 0.1);
  CHECK(p.str("mode") == "fast");
  CHECK(p.str("data") == (d / "data/input.bin").string());  // relative to the YAML file
  CHECK(p.str("out") == "/tmp/outdir/sub/o.bin");            // relative to the output folder
  CHECK(p.get<std::vector<std::string>>("tags") == std::vector<std::string>{"a", "c"});
  CHECK(p.get<DoubleMatrix>("waypoints")[1][1] == 0.5);
  CHECK(p.get<std::vector<std::int64_t>>("sizes") == std::vector<std::int64_t>{1, 2});
  CHECK_THROWS_AS(p.get<double>("count"), std::logic_error);
  CHECK_THROWS_AS(p.real("nonexistent"), std::logic_error);
}

TEST_CASE("inputs that make yaml-cpp's LoadAll loop forever are handled", "[config]") {
  // Found by the fuzzer (tools/fuzz): a stray flow entry at the top level.
  CHECK(parse_yaml(", extebt-2line: 7\n# ex\n", "f.yaml").is_null());
  CHECK(parse_yaml(",\n", "f.yaml").is_null());
  CHECK_THROWS_WITH(parse_yaml("a: 1\n---\nb: 2\n", "f.yaml"), "f.yaml:2:1: more than one YAML document ('---') in one file");
  CHECK_THROWS_WITH(parse_yaml("a: 1\n...\nb: 2\n", "f.yaml"), "f.yaml:3:1: more than one YAML document ('---') in one file");
  CHECK(parse_yaml("# c\n---\na: 1\n...\n# end\n", "f.yaml").find("a") != nullptr);
  CHECK(parse_yaml("a: |\n  ---x\n", "f.yaml").find("a")->text() == "---x\n");
}

TEST_CASE("YAML limits: alias cycles, alias bombs and deep nesting are located errors", "[config]") {
  auto message = [](const std::string& text) {
    try {
      parse_yaml(text, "mem.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(message("vars: {x: &a [*a]}\n"), Catch::Contains("mem.yaml:1:11") && Catch::Contains("alias cycle"));
  CHECK_THAT(message("x: &a {y: [1, *a]}\n"), Catch::Contains("alias cycle"));
  // Nine levels of nine aliases: 9^9 = 387 million nodes from 400 bytes.
  std::string bomb = "a: &a [l, l, l, l, l, l, l, l, l]\n";
  std::string prev = "a";
  for (const char* n : {"b", "c", "d", "e", "f", "g", "h", "i"}) {
    bomb += std::string(n) + ": &" + n + " [";
    for (int k = 0; k < 9; ++k) bomb += (k ? ", *" : "*") + prev;
    bomb += "]\n";
    prev = n;
  }
  CHECK_THAT(message(bomb), Catch::Contains("more than 1000000 nodes"));
  CHECK_THAT(message("x: " + std::string(65, '[') + std::string(65, ']') + "\n"), Catch::Contains("deeper than 64 levels"));
  // Shared, acyclic aliases within the limits are fine, and so are 63 levels.
  CHECK(message("a: &a [1, 2]\nb: [*a, *a]\n") == "accepted");
  CHECK(message("x: " + std::string(63, '[') + std::string(63, ']') + "\n") == "accepted");
  // 100 000 keys in one mapping: duplicates are found by hash, not by an O(n^2) scan.
  std::string wide;
  for (int k = 0; k < 100000; ++k) wide += "k" + std::to_string(k) + ": 1\n";
  CHECK(message(wide) == "accepted");
  CHECK_THAT(message(wide + "k17: 2\n"), Catch::Contains("mem.yaml:100001:1") && Catch::Contains("duplicate key (first set at line 18"));
}
