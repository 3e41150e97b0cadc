// The augplan command line, run as a separate process.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <fstream>
#include <chrono>
#include <cstdio>
#include <thread>

#include "augplan_test_support.hpp"

using namespace augplan;
namespace fs = std::filesystem;

namespace {
struct Result {
  int code;
  std::string out;
};
Result augplan_cli(const std::string& args) {
  const std::string cmd = std::string(AUGPLAN_BINARY_DIR "/bin/augplan ") + args +
                          " --plugin-path " AUGPLAN_BINARY_DIR "/test_plugins/good 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}
const std::string kPipeline = R"(
description: CLI test
clock: {dt: 0.5}
seed: 5
stages:
  counter: {type: test.counter, params: {count: 4}}
  noise: {type: test.noise, inputs: {in: counter.value}, params: {sigma: 0.5}}
  m: {type: test.to_metrics, inputs: {in: noise.out}}
)";
}  // namespace

TEST_CASE("augplan run writes metrics atomically and prints the timing table", "[cli]") {
  const fs::path d = test::temp_dir("cli_run");
  const fs::path p = test::write_file(d / "p.yaml", kPipeline);
  const Result r = augplan_cli("run " + p.string() + " --out " + (d / "m1.json").string() + " --timing " +
                               (d / "t.json").string());
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("ran 5 ticks (2.5 s simulated)"));
  CHECK_THAT(r.out, Catch::Contains("test.noise"));
  const std::string m1 = test::read_file(d / "m1.json");
  CHECK_THAT(m1, Catch::Contains("\"status\": \"ok\""));
  CHECK_THAT(m1, Catch::Contains("\"seed\": 5"));
  CHECK(fs::exists(d / "t.json"));
  // Same config, other thread count: byte-identical; another seed: different.
  REQUIRE(augplan_cli("run " + p.string() + " --threads 3 --quiet --out " + (d / "m2.json").string()).code == 0);
  CHECK(test::read_file(d / "m2.json") == m1);
  REQUIRE(augplan_cli("run " + p.string() + " seed=6 --quiet --out " + (d / "m3.json").string()).code == 0);
  CHECK(test::read_file(d / "m3.json") != m1);
  // Default location: <output-dir>/metrics.json
  REQUIRE(augplan_cli("run " + p.string() + " --quiet --output-dir " + (d / "od").string()).code == 0);
  CHECK(fs::exists(d / "od/metrics.json"));
  for (const auto& f : fs::directory_iterator(d)) CHECK(f.path().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("exit codes: invalid pipeline 2, failed run 1, bad plugin 3, unknown type 4", "[cli]") {
  const fs::path d = test::temp_dir("cli_codes");
  const fs::path bad = test::write_file(d / "bad.yaml", "stages:\n  c: {type: test.counter, params: {cuont: 1}}\n");
  Result r = augplan_cli("validate " + bad.string());
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("bad.yaml:2:36: stage 'c': key 'params.cuont': unknown parameter 'cuont' for "
                                    "test.counter (did you mean 'count'?)"));
  CHECK_THAT(r.out, Catch::Contains("1 error in"));

  const fs::path fail = test::write_file(d / "fail.yaml", R"(
stages:
  counter: {type: test.counter, params: {count: 0}}
  fail: {type: test.fail, inputs: {in: counter.value}, params: {at_tick: 2}}
  m: {type: test.to_metrics, inputs: {in: fail.out}}
)");
  r = augplan_cli("run " + fail.string() + " --out " + (d / "fail.json").string());
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("error: stage 'fail' (test.fail) failed at tick 2"));
  CHECK_THAT(test::read_file(d / "fail.json"), Catch::Contains("\"status\": \"failed\""));

  r = augplan_cli("plugins --plugin-path " + (d / "fake.so").string());
  CHECK(r.code == 2);  // a path on the command line must exist (a missing one is a typo, not skipped)
  CHECK_THAT(r.out, Catch::Contains("error: --plugin-path " + (d / "fake.so").string() + ": no such file or folder"));
  test::write_file(d / "fake.so", std::string(4096, 'x'));
  r = augplan_cli("plugins --plugin-path " + (d / "fake.so").string());
  CHECK(r.code == 3);
  CHECK_THAT(r.out, Catch::Contains("cannot load plugin '" + (d / "fake.so").string() + "'"));

  r = augplan_cli("inspect test.countr");
  CHECK(r.code == 4);
  CHECK_THAT(r.out, Catch::Contains("did you mean 'test.counter'?"));
  CHECK(augplan_cli("run " + (d / "missing.yaml").string()).code == 2);
}

TEST_CASE("plugins, inspect, graph, config and help", "[cli]") {
  const fs::path d = test::temp_dir("cli_intro");
  const fs::path p = test::write_file(d / "p.yaml", kPipeline);
  Result r = augplan_cli("plugins");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("test.counter"));
  CHECK_THAT(r.out, Catch::Contains("augplan_testkit 0.1.0"));
  CHECK_THAT(r.out, Catch::Contains("core.recorder"));

  r = augplan_cli("inspect test.params");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("voxel_size (double, m)  default: 0.1  range [0.01, 1]"));
  CHECK_THAT(r.out, Catch::Contains("mode (string)  default: \"fast\"  one of: fast merged simple"));
  CHECK_THAT(r.out, Catch::Contains("name (string)  default: (required)"));

  r = augplan_cli("graph " + p.string() + " --dot");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("digraph pipeline {"));
  CHECK_THAT(r.out, Catch::Contains("\"counter\" -> \"noise\""));

  r = augplan_cli("config " + p.string() + " noise.params.sigma=2 +vars.extra=1");
  REQUIRE(r.code == 0);
  const ConfigNode resolved = parse_yaml(r.out, "resolved");
  CHECK(resolved.find("stages")->find("noise")->find("params")->find("sigma")->text() == "2");
  CHECK(resolved.find("vars")->find("extra")->text() == "1");
  // --plugin-path takes one path: an override after it is an override, not a second path.
  r = augplan_cli("config " + p.string() + " --plugin-path " AUGPLAN_BINARY_DIR "/test_plugins/good noise.params.sigma=3");
  REQUIRE(r.code == 0);
  CHECK(parse_yaml(r.out, "resolved").find("stages")->find("noise")->find("params")->find("sigma")->text() == "3");

  for (const std::string sub : {"run", "validate", "plugins", "inspect", "graph", "config"}) {
    r = augplan_cli(sub + " --help");
    CHECK(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("--plugin-path"));
  }
  CHECK(augplan_cli("--version").out.find("augplan 0.1.0") != std::string::npos);
}

namespace {
// Whether process `pid` runs augplan (it has exec'd: the forked test process still has Catch2's
// handlers) and has a handler for `sig` (the SigCgt mask of /proc/<pid>/status).
bool catches_signal(pid_t pid, int sig) {
  std::error_code ec;
  if (fs::read_symlink("/proc/" + std::to_string(pid) + "/exe", ec).filename() != "augplan") return false;
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1u;
  return false;
}
}  // namespace

TEST_CASE("SIGTERM / SIGINT during augplan run keep the results: metrics.json says interrupted", "[cli]") {
  const fs::path d = test::temp_dir("cli_interrupt");
  // A source that never ends (about 1 us per tick), as the sweep tests' slow pipeline.
  const fs::path p = test::write_file(d / "p.yaml", R"(
clock: {dt: 0.001, max_ticks: 1000000000000}
seed: 1
stages:
  counter: {type: test.counter, params: {count: 0}}
  m: {type: test.to_metrics, inputs: {in: counter.value}, rate: 10}
)");
  for (int sig : {SIGTERM, SIGINT}) {
    const fs::path out = d / ("out" + std::to_string(sig));
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      freopen("/dev/null", "w", stdout);
      freopen("/dev/null", "w", stderr);
      execl(AUGPLAN_BINARY_DIR "/bin/augplan", "augplan", "run", p.c_str(), "--output-dir", out.c_str(), "--timing",
            (out / "timing.json").c_str(), "--ticks", "50000000", "--plugin-path", AUGPLAN_BINARY_DIR "/test_plugins/good",
            static_cast<char*>(nullptr));
      _exit(127);
    }
    // Wait until the run has installed its handler (SigCgt in /proc: slow under sanitizers),
    // then let it tick a little.
    for (int i = 0; i < 400 && !catches_signal(pid, sig); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    REQUIRE(catches_signal(pid, sig));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 128 + sig);  // 143 / 130
    const std::string m = test::read_file(out / "metrics.json");
    CHECK_THAT(m, Catch::Contains("\"status\": \"interrupted\""));
    CHECK_THAT(m, Catch::Contains("\"stop_reason\": \"interrupted by signal " + std::to_string(sig) + "\""));
    CHECK_THAT(m, Catch::Contains("\"stage\": \"m\""));  // the records of the ticks that ran
    CHECK(m.find("\"ticks\": 0,") == std::string::npos);
    CHECK(fs::exists(out / "timing.json"));
  }
}
