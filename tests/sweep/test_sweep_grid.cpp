// Sweep grammar, sweep files, expansion order, indices and seeds (in-process).
#include <catch2/catch.hpp>

#include "augplan_test_support.hpp"
#include "batches.hpp"
#include "grid.hpp"
#include "sweep_dir.hpp"
#include "sweep_functions.hpp"

using namespace augplan;
using namespace augplan::sweep;
namespace fs = std::filesystem;

namespace {
const fs::path kTiny = AUGPLAN_SOURCE_DIR "/tests/sweep/pipelines/tiny.yaml";

std::string grid_error(const std::vector<std::string>& args, bool multirun = true, const fs::path& pipeline = {}) {
  Grid g;
  g.pipeline = pipeline;
  try {
    add_cli_arguments(g, args, multirun, 2);
  } catch (const GridError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("values split at top-level commas only", "[sweep][grid]") {
  CHECK(split_top_level("a,b,c") == std::vector<std::string>{"a", "b", "c"});
  CHECK(split_top_level("[1,2,1],[0,0,0]") == std::vector<std::string>{"[1,2,1]", "[0,0,0]"});
  CHECK(split_top_level("{a: 1, b: [2,3]},{a: 2}") == std::vector<std::string>{"{a: 1, b: [2,3]}", "{a: 2}"});
  CHECK(split_top_level("'a,b',\"c,\\\"d\",e") == std::vector<std::string>{"'a,b'", "\"c,\\\"d\"", "e"});
  CHECK(split_top_level("0.25") == std::vector<std::string>{"0.25"});
  CHECK(split_top_level("") == std::vector<std::string>{""});
  CHECK_THROWS_WITH(split_top_level("[1,2"), "missing ']'");
  CHECK_THROWS_WITH(split_top_level("1,2]"), "unbalanced ']' at position 4");
  CHECK_THROWS_WITH(split_top_level("[1,2)"), "unbalanced ')' at position 5");
  CHECK_THROWS_WITH(split_top_level("a,,b"), "empty value at position 3");
  CHECK_THROWS_WITH(split_top_level("a,"), "empty value at the end");
  CHECK_THROWS_WITH(split_top_level("'a,b"), "unterminated ' quote");
}

TEST_CASE("command-line sweep arguments: axes, fixed values and errors naming the argument", "[sweep][grid]") {
  Grid g;
  add_cli_arguments(g, {"noise.params.sigma=0,0.5", "counter.params.count=3", "+clock.duration=2", "x.start=[1,2,1],[3,4,5]"},
                    true, 2);
  REQUIRE(g.axes.size() == 2);
  CHECK(g.axes[0].key == "noise.params.sigma");
  CHECK(g.axes[0].values == std::vector<std::string>{"0", "0.5"});
  CHECK(g.axes[1].values == std::vector<std::string>{"[1,2,1]", "[3,4,5]"});
  CHECK(g.fixed == std::vector<std::string>{"counter.params.count=3", "+clock.duration=2"});

  CHECK(grid_error({"a=1", "b=[1,2"}) == "argument 3 'b=[1,2': missing ']'");
  CHECK(grid_error({"a=1,,2"}) == "argument 2 'a=1,,2': empty value at position 3");
  CHECK(grid_error({"novalue"}) == "argument 2 'novalue': expected key=value or key=v1,v2,...");
  CHECK(grid_error({"a=1,1"}) == "argument 2 'a=1,1': a value is listed twice");
  CHECK(grid_error({"a=1,2", "a=3"}) == "sweep arguments: key 'a' is given twice");
  CHECK_THAT(grid_error({"a=1,2"}, false), Catch::StartsWith("argument 2 'a=1,2': several values need -m (multirun)"));
  CHECK_THAT(grid_error({"a=1,2"}, false), Catch::Contains("a=[1,2]"));
  // A list value without -m is one value, not a sweep.
  CHECK(grid_error({"a=[1,2]"}, false).empty());
}

TEST_CASE("expansion: cartesian product, last key fastest, trials innermost - seeds by trial", "[sweep][grid]") {
  Grid g;
  g.axes = {{"a", {"a0", "a1"}}, {"b", {"b0", "b1", "b2"}}};
  g.trials = 2;
  g.seed = 100;
  const std::vector<Cell> cells = expand(g);
  REQUIRE(cells.size() == 12);
  for (int i = 0; i < 12; ++i) {
    CHECK(cells[i].index == i);
    CHECK(cells[i].trial == i % 2);
    CHECK(cells[i].seed == 100 + i % 2);  // same trial -> same seed in every grid point
  }
  CHECK(cells[0].values == std::vector<std::string>{"a0", "b0"});
  CHECK(cells[1].values == std::vector<std::string>{"a0", "b0"});
  CHECK(cells[2].values == std::vector<std::string>{"a0", "b1"});
  CHECK(cells[7].values == std::vector<std::string>{"a1", "b0"});
  CHECK(cells[11].values == std::vector<std::string>{"a1", "b2"});
  g.fixed = {"c=1"};
  CHECK(cells[7].overrides(g) == std::vector<std::string>{"c=1", "a=a1", "b=b0", "++seed=101"});
  // No axes: one cell per trial.
  Grid single;
  single.trials = 3;
  CHECK(expand(single).size() == 3);
}

TEST_CASE("the base seed defaults to the pipeline's - seed cannot be swept", "[sweep][grid]") {
  Grid g;
  g.pipeline = kTiny;
  resolve_seed(g);
  CHECK(g.seed == 5);
  Grid h;
  h.pipeline = kTiny;
  add_cli_arguments(h, {"seed=1,2"}, true);
  CHECK_THROWS_WITH(resolve_seed(h), Catch::Contains("'seed' cannot be swept: use --trials"));
}

TEST_CASE("sweep files: grid, trials, seed, overrides - unknown keys name file and line", "[sweep][grid]") {
  const fs::path d = test::temp_dir("sweep_file");
  fs::copy_file(kTiny, d / "tiny.yaml");
  const fs::path ok = test::write_file(d / "ok.yaml", R"(pipeline: tiny.yaml
grid:
  noise.params.sigma: [0, 0.5]
  counter.params.start: [[1, 2], "x,y"]
  counter.params.step: 2
trials: 3
seed: 40
overrides: [counter.params.count=2]
)");
  const Grid g = load_sweep_file(ok);
  CHECK(g.pipeline == d / "tiny.yaml");
  REQUIRE(g.axes.size() == 2);
  CHECK(g.axes[1].values == std::vector<std::string>{"[1, 2]", "\"x,y\""});
  CHECK(g.fixed == std::vector<std::string>{"counter.params.count=2", "counter.params.step=2"});
  CHECK(g.trials == 3);
  CHECK(g.seed == 40);
  CHECK(expand(g).size() == 12);

  const fs::path bad = test::write_file(d / "bad.yaml", "pipeline: tiny.yaml\ngrid: {a: [1, 2]}\ntrails: 3\n");
  CHECK_THROWS_WITH(load_sweep_file(bad), (d / "bad.yaml").string() + ":3:1: unknown key 'trails' (did you mean "
                                                                      "'trials'?); a sweep file has pipeline, grid, "
                                                                      "trials, seed, overrides, description");
  const fs::path bad_trials = test::write_file(d / "bad2.yaml", "pipeline: tiny.yaml\ntrials: 0\n");
  CHECK_THROWS_WITH(load_sweep_file(bad_trials), Catch::EndsWith("bad2.yaml:2:9: 'trials' must be at least 1"));
  const fs::path bad_grid = test::write_file(d / "bad3.yaml", "pipeline: tiny.yaml\ngrid:\n  a: []\n");
  CHECK_THROWS_WITH(load_sweep_file(bad_grid), Catch::EndsWith("bad3.yaml:3:3: grid key 'a': no values"));
  const fs::path missing = test::write_file(d / "bad4.yaml", "pipeline: nope.yaml\n");
  CHECK_THROWS_WITH(load_sweep_file(missing), Catch::Contains("bad4.yaml:1:11: pipeline '"));
}

TEST_CASE("sweep.json round trip - same_cells ignores the run settings but not the grid", "[sweep][grid]") {
  SweepSpec a;
  a.grid.pipeline = kTiny;
  a.grid.axes = {{"noise.params.sigma", {"0", "1"}}};
  a.grid.trials = 2;
  a.grid.seed = 3;
  a.cells = 4;
  a.run.timeout_s = 5;
  a.run.max_ticks = 10;
  const SweepSpec b = sweep_from_json(to_json(a));
  CHECK(to_json(b) == to_json(a));
  SweepSpec c = b;
  c.run.timeout_s = 9;
  c.run.threads = 2;
  c.command = "other";
  CHECK(same_cells(a, c));
  c.grid.trials = 3;
  CHECK_FALSE(same_cells(a, c));
  SweepSpec d = b;
  d.run.max_ticks = 11;  // changes the results
  CHECK_FALSE(same_cells(a, d));
}

namespace {
const fs::path kOnline = AUGPLAN_SOURCE_DIR "/pipelines/paper/online_planning.yaml";

std::vector<std::string> axis_values(const std::vector<std::string>& args, const fs::path& pipeline = kTiny) {
  Grid g;
  g.pipeline = pipeline;
  add_cli_arguments(g, args, true, 2);
  REQUIRE(g.axes.size() == 1);
  return g.axes[0].values;
}

std::string function_error(const std::vector<std::string>& args, const fs::path& pipeline = kOnline,
                           bool multirun = true) {
  return grid_error(args, multirun, pipeline);
}
}  // namespace

TEST_CASE("Hydra's sweep functions: range, choice, glob over a variable's include files", "[sweep][grid]") {
  using V = std::vector<std::string>;
  // range: Python's semantics, integers and floats (start + k * step, no accumulated rounding).
  CHECK(axis_values({"a=range(0, 4)"}) == V{"0", "1", "2", "3"});
  CHECK(axis_values({"a=range(3)"}) == V{"0", "1", "2"});
  CHECK(axis_values({"a=range(10, 0, -3)"}) == V{"10", "7", "4", "1"});
  CHECK(axis_values({"a=range(0.1, 0.5, 0.1)"}) == V{"0.1", "0.2", "0.3", "0.4"});
  CHECK(axis_values({"a=range(0, 1, 0.25)"}) == V{"0.0", "0.25", "0.5", "0.75"});
  CHECK(axis_values({"a=range(start=2, stop=5)"}) == V{"2", "3", "4"});
  CHECK(axis_values({"vars.pair=range(0, 42)"}).size() == 42);
  // choice: the listed values; functions and plain values mix in one argument.
  CHECK(axis_values({"a=choice(x, [1, 2], 'y,z')"}) == V{"x", "[1, 2]", "'y,z'"});
  CHECK(axis_values({"a=range(0, 2),7"}) == V{"0", "1", "7"});
  // glob: the files a pipeline include names ${sensor} in (configs/sensors/*.yaml), sorted.
  CHECK(axis_values({"vars.sensor=glob(augmented*)"}, kOnline) ==
        V{"augmented", "augmented_ip_basic", "augmented_nearest"});
  CHECK(axis_values({"vars.sensor=glob([raw*, sparse])"}, kOnline) == V{"raw", "raw_10m", "sparse"});
  CHECK(axis_values({"vars.sensor=glob(*, exclude=[augmented*, lidar, raw*])"}, kOnline) == V{"ground_truth", "sparse"});
  CHECK(axis_values({"vars.map=glob(*)"}, kOnline) == V{"octomap", "tsdf"});
  CHECK(declared_choices("vars.worlds", kOnline).size() >= 2);

  // Bad forms name the argument and what was expected.
  CHECK(function_error({"a=range(0, 3, 0)"}) == "argument 2 'a=range(0, 3, 0)': range(...): step must not be 0");
  CHECK(function_error({"a=range(5, 1)"}) == "argument 2 'a=range(5, 1)': range(5, 1, 1) is empty");
  CHECK(function_error({"a=range(0, x)"}) ==
        "argument 2 'a=range(0, x)': range(...): stop must be a finite number, not 'x'");
  CHECK(function_error({"a=range(1, 2, 3, 4)"}) ==
        "argument 2 'a=range(1, 2, 3, 4)': range(start, stop[, step]) takes 1 to 3 arguments, got 4");
  CHECK(function_error({"a=range(0, 2, size=3)"}) ==
        "argument 2 'a=range(0, 2, size=3)': range(...) has no argument 'size' (start, stop, step)");
  CHECK(function_error({"a=choice()"}) == "argument 2 'a=choice()': choice(a, b, ...) takes one or more values");
  CHECK(function_error({"a=choice(1, 1)"}) == "argument 2 'a=choice(1, 1)': a value is listed twice");
  CHECK(function_error({"a=shuffle(1, 2)"}) ==
        "argument 2 'a=shuffle(1, 2)': Hydra's shuffle(...) is not offered by augplan sweep (range, choice, glob are)");
  CHECK(function_error({"a=range(0, 2)"}, kOnline, false) ==
        "argument 2 'a=range(0, 2)': sweep functions (range, choice, glob) need -m (multirun)");
  CHECK_THAT(function_error({"vars.sensor=glob(nothing*)"}),
             Catch::StartsWith("argument 2 'vars.sensor=glob(nothing*)': glob(...) matches none of vars.sensor's "
                               "choices (augmented, augmented_ip_basic"));
  CHECK_THAT(function_error({"vars.radius=glob(*)"}),
             Catch::Contains("vars.radius has no declared choices: no include of ") && Catch::Contains("names ${radius}"));
  CHECK_THAT(function_error({"stages.map.type=glob(*)"}),
             Catch::Contains("glob(...) applies to a pipeline variable vars.NAME"));
  // A quoted value is plain text, not a call.
  CHECK(function_error({"a=\"range(0, 2)\""}).empty());

  // Sweep files take the same functions, with file:line:col in errors.
  const fs::path dir = test::temp_dir("sweep_functions");
  const auto file = test::write_file(dir / "s.yaml", "pipeline: " + kOnline.string() +
                                                         "\ngrid:\n  vars.pair: range(0, 42, 7)\n"
                                                         "  vars.sensor: [glob(aug*_*), sparse]\n");
  const Grid g = load_sweep_file(file);
  REQUIRE(g.axes.size() == 2);
  CHECK(g.axes[0].values == V{"0", "7", "14", "21", "28", "35"});
  CHECK(g.axes[1].values == V{"augmented_ip_basic", "augmented_nearest", "sparse"});
  const auto bad = test::write_file(dir / "bad.yaml", "pipeline: " + kOnline.string() + "\ngrid:\n  vars.pair: range(0, 0)\n");
  CHECK_THROWS_WITH(load_sweep_file(bad), Catch::Contains("bad.yaml:3:14: grid key 'vars.pair': range(0, 0, 1) is empty"));
}

TEST_CASE("batches: guided sizes shrink to single cells, never span a gap, fixed sizes when asked", "[sweep]") {
  std::vector<int> todo(480);
  for (int i = 0; i < 480; ++i) todo[i] = i;
  const auto guided = plan_batches(todo, 2, 0);
  std::vector<std::size_t> sizes;
  int next = 0;
  for (const auto& b : guided) {
    sizes.push_back(b.size());
    for (const int index : b) CHECK(index == next++);  // every cell once, in order
  }
  CHECK(next == 480);
  REQUIRE(sizes.size() >= 4);
  CHECK(sizes.front() == 64);                             // 480 / 4 = 120, capped
  CHECK(std::is_sorted(sizes.rbegin(), sizes.rend()));   // non-increasing
  CHECK(sizes[sizes.size() - 1] == 1);
  CHECK(sizes[sizes.size() - 2] == 1);
  CHECK(sizes.size() < 40);                               // not one process per cell
  // 42 cells on 2 jobs: ceil(42/4) = 11, then ceil(31/4) = 8, ceil(23/4) = 6, ...
  const auto small = plan_batches({todo.begin(), todo.begin() + 42}, 2, 0);
  REQUIRE(small.size() >= 3);
  CHECK(small[0].size() == 11);
  CHECK(small[1].size() == 8);
  CHECK(small[2].size() == 6);
  // A gap (cells 3-4 done earlier) ends a batch; fixed sizes are kept.
  const auto fixed = plan_batches({0, 1, 2, 5, 6, 7, 8, 9}, 1, 3);
  REQUIRE(fixed.size() == 3);
  CHECK(fixed[0] == std::vector<int>{0, 1, 2});
  CHECK(fixed[1] == std::vector<int>{5, 6, 7});
  CHECK(fixed[2] == std::vector<int>{8, 9});
}
