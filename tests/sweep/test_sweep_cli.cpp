// `augplan sweep`, `run-cell` and `collect` as separate processes: the local backend, resume
// after kill -9, crashing and hanging cells, collect on partial results.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "augplan_test_support.hpp"

using namespace augplan;
namespace fs = std::filesystem;

namespace {
const std::string kBin = AUGPLAN_BINARY_DIR "/bin/augplan";
const std::string kPlugins = " --plugin-path " AUGPLAN_BINARY_DIR "/test_plugins/good";
const std::string kTiny = AUGPLAN_SOURCE_DIR "/tests/sweep/pipelines/tiny.yaml";
const std::string kSlow = AUGPLAN_SOURCE_DIR "/tests/sweep/pipelines/slow.yaml";

struct Result {
  int code;
  std::string out;
};
Result sh(const std::string& args) {
  FILE* p = popen((kBin + " " + args + " 2>&1").c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

int count_files(const fs::path& dir, const std::string& name) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && fs::exists(e.path() / name)) ++n;
  return n;
}

// How often each cell reached `what` ("done", "failed", "start") in DIR/events.log.
std::map<int, int> events(const fs::path& dir, const std::string& what) {
  std::map<int, int> n;
  std::istringstream in(test::read_file(dir / "events.log"));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    long long t;
    std::string kind;
    int cell;
    if (ls >> t >> kind >> cell && kind == what) ++n[cell];
  }
  return n;
}
}  // namespace

TEST_CASE("a local sweep runs every cell in its own folder with the cell's overrides and seed", "[sweep][cli]") {
  const fs::path d = test::temp_dir("sweep_local") / "s";
  const Result r = sh("sweep " + kTiny + " -m noise.params.sigma=0,0.5 counter.params.start=[10],[20] --trials 2 --out " +
                      d.string() + " --jobs 2 --progress-interval 100" + kPlugins);
  INFO(r.out);
  REQUIRE(r.code == 2);  // start is a double, not a list: validated before anything runs
  CHECK_THAT(r.out, Catch::Contains("cell 0 (noise.params.sigma=0 counter.params.start=[10]):"));
  CHECK_FALSE(fs::exists(d / "0" / "DONE"));

  const Result ok = sh("sweep " + kTiny + " -m noise.params.sigma=0,0.5 counter.params.start=10,20 --trials 2 --out " +
                       d.string() + " --jobs 2" + kPlugins);
  INFO(ok.out);
  REQUIRE(ok.code == 0);
  CHECK_THAT(ok.out, Catch::Contains("8 cells: 8 done, 0 failed"));
  const auto lines = test::read_file(d / "cells.jsonl");
  CHECK_THAT(lines, Catch::StartsWith(R"({"index":0,"overrides":["noise.params.sigma=0","counter.params.start=10","++seed=5"],"seed":5,"trial":0,)"));
  for (int i = 0; i < 8; ++i) {
    const fs::path c = d / std::to_string(i);
    for (const char* f : {"resolved.yaml", "metrics.json", "timing.json", "log.txt", "DONE"}) CHECK(fs::exists(c / f));
    CHECK_FALSE(fs::exists(c / "log.txt.part"));
  }
  // Cell 3 = sigma 0, start 20, trial 1: values exactly 20..23 and its own seed.
  const std::string m3 = test::read_file(d / "3" / "metrics.json");
  CHECK_THAT(m3, Catch::Contains("\"seed\": 6"));
  CHECK_THAT(m3, Catch::Contains("\"value\": 23.0"));
  CHECK_THAT(test::read_file(d / "3" / "resolved.yaml"), Catch::Contains("start: 20"));
  // Same trial, same seed: the noise of (sigma 0.5, start 10) and (sigma 0.5, start 20) is identical.
  const Result c = sh("collect " + d.string() + " --bar value --dist value");
  INFO(c.out);
  REQUIRE(c.code == 0);
  const std::string md = test::read_file(d / "collect" / "summary.md");
  CHECK_THAT(md, Catch::Contains("| 0 | 10 | 2/0/0 | 11.5 ± 1.195 (8) |"));  // 10..13 twice
  CHECK(fs::file_size(d / "collect" / "bar_value.png") > 1000);
  CHECK(fs::file_size(d / "collect" / "dist_value.png") > 1000);
  // Rerunning the same command runs nothing; a different grid in the same folder is refused.
  const Result again = sh("sweep " + kTiny + " -m noise.params.sigma=0,0.5 counter.params.start=10,20 --trials 2 --out " +
                          d.string() + kPlugins);
  CHECK(again.code == 0);
  CHECK_THAT(again.out, Catch::Contains("8 already done; running 0"));
  const Result other = sh("sweep " + kTiny + " -m noise.params.sigma=0,1 --out " + d.string() + kPlugins);
  CHECK(other.code == 2);
  CHECK_THAT(other.out, Catch::Contains("holds a different sweep"));
  CHECK(events(d, "start").size() == 8);
}

TEST_CASE("an override after --plugin-path is an override of every cell, not a second plugin path", "[sweep][cli]") {
  const fs::path d = test::temp_dir("sweep_plugin_path") / "s";
  const Result r = sh("sweep " + kTiny + kPlugins + " noise.params.sigma=0.25 -m counter.params.start=10,20 --out " +
                      d.string() + " --jobs 1");
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK_THAT(test::read_file(d / "cells.jsonl"),
             Catch::StartsWith(R"({"index":0,"overrides":["noise.params.sigma=0.25","counter.params.start=10",)"));
  CHECK_THAT(test::read_file(d / "1" / "resolved.yaml"), Catch::Contains("sigma: 0.25"));
  const Result missing = sh("sweep " + kTiny + " --plugin-path " + (d / "no_such_folder").string() + " --out " +
                            (d.parent_path() / "t").string());
  CHECK(missing.code == 2);
  CHECK_THAT(missing.out, Catch::Contains("no such file or folder"));
}

TEST_CASE("kill -9 of the sweep loses nothing finished - the rerun completes every cell exactly once, and a second "
          "sweep on a running folder is refused", "[sweep][cli]") {
  const fs::path d = test::temp_dir("sweep_resume") / "s";
  const std::string args = "sweep " + kSlow +
                           " -m scale.params.factor=1,2,3,4,5,6,7,8 clock.max_ticks=1500000 --jobs 2 --trials-per-process 4 --out " + d.string() +
                           kPlugins;
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stderr);
    execl("/bin/sh", "sh", "-c", ("exec " + kBin + " " + args).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(d) || count_files(d, "DONE") < 2) {
    REQUIRE(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // A second sweep on the same folder while the first runs is refused, naming the holder.
  const Result second = sh(args);
  CHECK(second.code == 2);
  CHECK_THAT(second.out, Catch::Contains("is locked by a running sweep (host ") &&
                             Catch::Contains(", pid " + std::to_string(pid) + ", since "));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  CHECK(WIFSIGNALED(status));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the cells in flight stop (their parent died)
  const int done_before = count_files(d, "DONE");
  CHECK(done_before >= 2);
  CHECK(done_before < 8);
  CHECK(count_files(d, "FAILED") == 0);  // interrupted cells stay pending
  std::map<int, std::string> kept;
  for (int i = 0; i < 8; ++i)
    if (fs::exists(d / std::to_string(i) / "DONE")) kept[i] = test::read_file(d / std::to_string(i) / "DONE");

  const Result r = sh(args);
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains(std::to_string(done_before) + " already done"));
  CHECK(count_files(d, "DONE") == 8);
  const auto done = events(d, "done");
  CHECK(done.size() == 8);
  for (const auto& [cell, n] : done) CHECK(n == 1);
  for (const auto& [i, text] : kept) CHECK(test::read_file(d / std::to_string(i) / "DONE") == text);
}

TEST_CASE("a crashing cell is recorded FAILED with its log while the others finish", "[sweep][cli]") {
  const fs::path d = test::temp_dir("sweep_crash") / "s";
  const std::string args =
      "sweep " + kTiny + " -m fail.params.at_tick=1000,2 noise.params.sigma=0 --trials 2 --out " + d.string() + kPlugins;
  const Result r = sh(args);
  INFO(r.out);
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("4 cells: 2 done, 2 failed"));
  CHECK_THAT(r.out, Catch::Contains("cell 2: exit code 1 (run failed): error: stage 'fail' (test.fail) failed at tick 2"));
  for (int i : {0, 1}) CHECK(fs::exists(d / std::to_string(i) / "DONE"));
  for (int i : {2, 3}) {
    const fs::path c = d / std::to_string(i);
    CHECK_FALSE(fs::exists(c / "DONE"));
    const std::string failed = test::read_file(c / "FAILED");
    CHECK_THAT(failed, Catch::Contains("\"exit_code\": 1"));
    CHECK_THAT(failed, Catch::Contains("deliberate failure"));
    CHECK_THAT(test::read_file(c / "log.txt"), Catch::Contains("deliberate failure"));
    CHECK(fs::exists(c / "metrics.json"));  // the records before the failure are kept
  }
  // --no-retry-failed leaves them alone; a plain rerun retries them (and they fail again).
  const std::string failed2 = test::read_file(d / "2" / "FAILED");
  CHECK(sh(args + " --no-retry-failed").code == 1);
  CHECK(test::read_file(d / "2" / "FAILED") == failed2);
  CHECK(events(d, "failed")[2] == 1);
  CHECK(sh(args).code == 1);
  CHECK(events(d, "failed")[2] == 2);
  CHECK(events(d, "done")[0] == 1);
  const Result st = sh("sweep --status " + d.string());
  CHECK(st.code == 1);
  CHECK_THAT(st.out, Catch::Contains("4 cells: 2 done, 2 failed"));
}

TEST_CASE("one worker runs many trials, a crashing trial is FAILED and a fresh worker runs the rest", "[sweep][cli]") {
  const fs::path d = test::temp_dir("sweep_batch") / "s";
  // 12 trials of one grid point; the trials whose last noisy value exceeds 3.3 abort (SIGABRT).
  const std::string args = "sweep " + kTiny + " fail.params.when_above=3.3 fail.params.crash=true --trials 12 --jobs 1 "
                           "--trials-per-process 12 --out " + d.string() + kPlugins;
  const Result r = sh(args);
  INFO(r.out);
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("up to 12 consecutive cells per worker"));
  int done = 0, crashed = 0;
  for (int i = 0; i < 12; ++i) {
    const fs::path c = d / std::to_string(i);
    if (fs::exists(c / "DONE")) {
      ++done;
      // Each trial's records are those of a fresh run with its seed (cells.jsonl: seed 5 + trial).
      const fs::path fresh = test::temp_dir("sweep_batch_fresh" + std::to_string(i));
      REQUIRE(sh("run " + kTiny + " fail.params.when_above=3.3 fail.params.crash=true --seed " + std::to_string(5 + i) +
                 " --output-dir " + fresh.string() + " --quiet" + kPlugins).code == 0);
      CHECK(test::read_file(c / "metrics.json") == test::read_file(fresh / "metrics.json"));
    } else {
      ++crashed;
      CHECK_THAT(test::read_file(c / "FAILED"), Catch::Contains("\"reason\": \"signal 6 (Aborted)\""));
      CHECK(fs::exists(c / "log.txt"));
    }
  }
  REQUIRE(crashed >= 1);
  REQUIRE(done >= 1);
  // Worker processes (the pid of each "start" event): one, plus one after each crash that
  // was not the last trial.
  std::set<std::string> pids;
  std::istringstream in(test::read_file(d / "events.log"));
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string t, kind, index, host, pid;
    if (ls >> t >> kind >> index >> host >> pid && kind == "start") pids.insert(pid);
  }
  CHECK(pids.size() <= static_cast<std::size_t>(crashed) + 1);
  CHECK(pids.size() < 12);
  // The rerun runs only the failed trials.
  const Result again = sh(args);
  CHECK_THAT(again.out, Catch::Contains(std::to_string(done) + " already done"));
  for (const auto& [cell, n] : events(d, "done")) CHECK(n == 1);
}

TEST_CASE("a hanging cell is killed by --timeout and recorded FAILED", "[sweep][cli]") {
  const fs::path d = test::temp_dir("sweep_timeout") / "s";
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = sh("sweep " + kSlow + " -m counter.params.count=4,0 --timeout 1 --out " + d.string() + kPlugins);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.out);
  CHECK(r.code == 1);
  CHECK(fs::exists(d / "0" / "DONE"));
  const std::string failed = test::read_file(d / "1" / "FAILED");
  CHECK_THAT(failed, Catch::Contains("\"reason\": \"timeout: killed after 1 s\""));
  CHECK(wall > 1.0);
  CHECK(wall < 10.0);
  CHECK_THAT(r.out, Catch::Contains("cell 1: timeout: killed after 1 s"));
}

TEST_CASE("collect works on partial results and lists failed and missing cells", "[sweep][cli]") {
  const fs::path d = test::temp_dir("sweep_partial") / "s";
  REQUIRE(sh("sweep " + kTiny + " -m fail.params.at_tick=1000,2 noise.params.sigma=0 --trials 3 --dry-run --out " +
             d.string() + kPlugins)
              .code == 0);
  for (int i : {0, 1, 3}) REQUIRE(sh("run-cell " + d.string() + " --cell " + std::to_string(i) + " --quiet").code ==
                                  (i == 3 ? 1 : 0));
  const Result st = sh("sweep --status " + d.string());
  CHECK(st.code == 3);
  CHECK_THAT(st.out, Catch::Contains("6 cells: 2 done, 1 failed, 3 pending"));
  const Result c = sh("collect " + d.string() + " --out " + (d / "col").string() + " --bar success");
  INFO(c.out);
  CHECK(c.code == 2);  // no `success` metric: the tables are written, the plot is an error
  CHECK_THAT(c.out, Catch::Contains("--bar success: no record has this metric"));
  CHECK_THAT(c.out, Catch::Contains("6 cells: 2 done, 1 failed, 3 missing"));
  const std::string csv = test::read_file(d / "col" / "results.csv");
  CHECK_THAT(csv, Catch::StartsWith("cell,trial,seed,fail.params.at_tick,status,stage,tick,time,summary,value,count,sum,label.stage\n"
                                    "0,0,5,1000,done,m,0,0,false,0,,,\n"));
  CHECK_THAT(csv, Catch::Contains("\n1,1,6,1000,done,m,3,1.5,false,3,,,\n"));
  CHECK_THAT(csv, Catch::Contains("\n1,1,6,1000,done,m,5,2.5,true,,4,6,m\n"));  // the summary record
  CHECK_THAT(csv, Catch::Contains("\n3,0,5,2,failed,m,1,0.5,false,1,,,\n3,0,5,2,failed,m,3,1.5,true,,2,1,m\n"));  // records before the failure, and the summary
  const std::string md = test::read_file(d / "col" / "summary.md");
  CHECK_THAT(md, Catch::Contains("| 1000 | 2/0/1 | 1.5 ± 1.195 (8) | 4 ± 0 (2) | 6 ± 0 (2) |"));
  CHECK_THAT(md, Catch::Contains("| 2 | 0/1/2 | 0.5 ± 0.7071 (2) | 2 ± 0 (1) | 1 ± 0 (1) |"));
  CHECK_THAT(md, Catch::Contains("* cell 3: exit code 1 (run failed)"));
  CHECK_THAT(md, Catch::Contains("## Missing cells (not run yet, running, or interrupted)\n\n2, 4, 5\n"));
}
