// Plugin loading: good plugins, and every way a library can be refused.
#include <catch2/catch.hpp>

#include "augplan_test_support.hpp"

using namespace augplan;
namespace fs = std::filesystem;

namespace {
const fs::path kBad = AUGPLAN_BINARY_DIR "/test_plugins/bad";
const fs::path kGood = AUGPLAN_BINARY_DIR "/test_plugins/good";

using augplan::test::load_error;
}  // namespace

TEST_CASE("a good plugin registers its stage types with their library", "[loader]") {
  PluginRegistry r;
  r.load_search_path({kGood});
  REQUIRE(r.find("test.counter") != nullptr);
  CHECK(r.library_of("test.counter")->name == "augplan_testkit");
  CHECK(r.library_of("test.counter")->framework_version == kFrameworkVersion);
  CHECK(r.find("test.nope") == nullptr);
  const auto names = r.type_names();
  CHECK(std::is_sorted(names.begin(), names.end()));
}

TEST_CASE("a library that is not a plugin is refused by name", "[loader]") {
  const fs::path lib = kBad / "not_a_plugin/libaugplan_bad_not_a_plugin.so";
  CHECK(load_error({lib}) == "plugin '" + lib.string() +
                                 "' is not an augplan plugin: it has no entry point 'augplan_plugin_entry' "
                                 "(define one with AUGPLAN_PLUGIN in <augplan/plugin.hpp>)");
}

TEST_CASE("a file that is not a shared library gives dlerror verbatim", "[loader]") {
  const fs::path fake = test::write_file(test::temp_dir("fake_so") / "fake.so", std::string(4096, 'x'));
  const std::string err = load_error({fake});
  CHECK(err.rfind("cannot load plugin '" + fake.string() + "': ", 0) == 0);
  CHECK(err.find("invalid ELF header") != std::string::npos);
}

TEST_CASE("ABI and framework version mismatches name both versions", "[loader]") {
  const fs::path abi = kBad / "abi_mismatch/libaugplan_bad_abi_mismatch.so";
  CHECK(load_error({abi}) == "plugin '" + abi.string() +
                                 "' (library 'abi_mismatch') was built for plugin ABI 999 (augplan 0.1.0), "
                                 "but this augplan " + kFrameworkVersion + " has plugin ABI " +
                                 std::to_string(kPluginAbiVersion) + ": rebuild the plugin against this SDK");
  const fs::path fw = kBad / "framework_mismatch/libaugplan_bad_framework_mismatch.so";
  CHECK(load_error({fw}) == "plugin '" + fw.string() +
                                "' (library 'framework_mismatch') was built against augplan 9.3.0, but this is "
                                "augplan " + kFrameworkVersion + " (major.minor must match): rebuild the plugin "
                                "against this SDK");
}

TEST_CASE("a missing dependency symbol is reported with dlerror's text", "[loader]") {
  const fs::path lib = kBad / "missing_symbol/libaugplan_bad_missing_symbol.so";
  const std::string err = load_error({lib});
  CHECK(err.rfind("cannot load plugin '" + lib.string() + "': ", 0) == 0);
  CHECK(err.find("undefined symbol: augplan_symbol_that_does_not_exist") != std::string::npos);
}

TEST_CASE("a stage type defined by two libraries names both", "[loader]") {
  const fs::path dup = kBad / "duplicate/libaugplan_bad_duplicate.so";
  const std::string err = load_error({kGood, dup});
  CHECK(err == "stage type 'test.counter' is defined twice: by '" + (kGood / "libaugplan_testkit.so").string() +
                   "' (library 'augplan_testkit') and by '" + dup.string() + "' (library 'duplicate_types')");
}

TEST_CASE("search path: earlier entries shadow later copies, missing folders are skipped", "[loader]") {
  const fs::path copy = test::temp_dir("shadow");
  fs::copy_file(kGood / "libaugplan_testkit.so", copy / "libaugplan_testkit.so");
  PluginRegistry r;
  r.load_search_path({copy, kGood, "/nonexistent/augplan/plugins"});
  REQUIRE(r.libraries().size() == 1);
  CHECK(r.libraries()[0]->path == copy / "libaugplan_testkit.so");
}

TEST_CASE("search_path order: --plugin-path, AUGPLAN_PLUGIN_PATH, then the installation", "[loader]") {
  ::setenv("AUGPLAN_PLUGIN_PATH", "/env/a:/env/b", 1);
  const auto p = PluginRegistry::search_path({"/cli"});
  ::unsetenv("AUGPLAN_PLUGIN_PATH");
  REQUIRE(p.size() == 4);
  CHECK(p[0] == "/cli");
  CHECK(p[1] == "/env/a");
  CHECK(p[2] == "/env/b");
  CHECK(p[3].filename() == "plugins");
  CHECK(fs::exists(p[3] / "libaugplan_core.so"));  // the build tree mirrors the install layout
}

TEST_CASE("invalid specs are refused at registration", "[loader]") {
  struct S : Stage {
    explicit S(StageContext&) {}
    void process(Io&) override {}
  };
  PluginRegistry r;
  CHECK_THROWS_WITH(r.add_builtin("x", {StageSpec::of<S>("NoDot", "")}),
                    Catch::Contains("type names look like 'family.name'"));
  StageSpec twice = StageSpec::of<S>("x.twice", "");
  twice.param(ParamSpec::real("a", 1)).param(ParamSpec::real("a", 2));
  CHECK_THROWS_WITH(r.add_builtin("y", {twice}), Catch::Contains("parameter 'a' declared twice"));
}

TEST_CASE("manifests index a plugin without loading it until a type is used", "[loader]") {
  const fs::path d = test::temp_dir("manifest");
  const fs::path so = d / "libaugplan_testkit.so";
  fs::copy_file(kGood / "libaugplan_testkit.so", so);
  PluginRegistry::write_manifest(so);
  const std::string manifest = test::read_file(so.string() + ".manifest");
  CHECK_THAT(manifest, Catch::StartsWith("augplan-plugin-manifest 1\n"));
  CHECK_THAT(manifest, Catch::Contains("library augplan_testkit 0.1.0\n"));
  CHECK_THAT(manifest, Catch::Contains("type test.counter\n"));
  {
    PluginRegistry r;
    r.load_search_path({d});
    REQUIRE(r.libraries().size() == 1);
    CHECK_FALSE(r.libraries()[0]->loaded);
    CHECK(r.library_of("test.params")->name == "augplan_testkit");
    const auto names = r.type_names();
    CHECK(std::find(names.begin(), names.end(), "test.accumulate") != names.end());
    const StageSpec* spec = r.find("test.params");  // loads the library now
    REQUIRE(spec);
    CHECK(r.libraries()[0]->loaded);
    CHECK(spec->params.size() == 11);
    CHECK(r.find("test.counter")->type == "test.counter");
  }
  SECTION("a stale manifest is ignored and the library is loaded") {
    std::string stale = manifest;
    stale.replace(stale.find("size "), 5, "size 1");
    test::write_file(so.string() + ".manifest", stale);
    PluginRegistry r;
    r.load_search_path({d});
    CHECK(r.libraries()[0]->loaded);
  }
  SECTION("a manifest that promises a type the library lacks is an error when loading") {
    test::write_file(so.string() + ".manifest", manifest + "type test.ghost\n");
    PluginRegistry r;
    r.load_search_path({d});
    CHECK_THROWS_WITH(r.find("test.ghost"), Catch::Contains("does not define stage type 'test.ghost' listed in its manifest"));
  }
  SECTION("duplicates are found from manifests too") {
    CHECK(load_error({d, kBad / "duplicate/libaugplan_bad_duplicate.so"}).find("is defined twice") != std::string::npos);
  }
}
