// The message contract of SDK ABI 3: PlanStatus::Unknown as the default status, namespaced
// plugin message names, and one layout per message type name across the loaded libraries.
#include <catch2/catch.hpp>

#include "augplan/codec.hpp"
#include "augplan/heading_command.hpp"
#include "augplan/messages.hpp"
#include "augplan_test_support.hpp"
#include "plugins/test_number.hpp"

using namespace augplan;
namespace fs = std::filesystem;
using Catch::Contains;

namespace {
const fs::path kBad = AUGPLAN_BINARY_DIR "/test_plugins/bad";
const fs::path kLayoutA = kBad / "layout_a/libaugplan_bad_layout_a.so";
const fs::path kLayoutB = kBad / "layout_b/libaugplan_bad_layout_b.so";

struct Nothing final : Stage {
  explicit Nothing(StageContext&) {}
  void process(Io&) override {}
};

using augplan::test::load_error;
}  // namespace

TEST_CASE("the version header is the project's version, the ABI is 4", "[messages]") {
  CHECK(std::string(kFrameworkVersion) == AUGPLAN_PROJECT_VERSION);  // project(augplan VERSION ...)
  CHECK(kPluginAbiVersion == 4);
}

TEST_CASE("Path and Trajectory say Unknown until their producer sets a status", "[messages]") {
  CHECK(Path{}.status == PlanStatus::Unknown);
  CHECK(Trajectory{}.status == PlanStatus::Unknown);
  CHECK(std::string(to_string(PlanStatus::Unknown)) == "unknown");
  // Appended: the earlier values keep their numbers (recordings, tables).
  CHECK(static_cast<int>(PlanStatus::Success) == 0);
  CHECK(static_cast<int>(PlanStatus::Failed) == 6);
  CHECK(static_cast<int>(PlanStatus::Unknown) == 7);
  Trajectory t;
  std::string bytes;
  encode_message(t, bytes);
  CHECK(message_cast<Trajectory>(decode_message("Trajectory", bytes))->status == PlanStatus::Unknown);
}

TEST_CASE("Pose names its transform by its frames", "[messages]") {
  Pose camera;
  camera.child_frame_id = "camera";
  camera.T_parent_child.translation() = Eigen::Vector3d(1, 2, 3);
  // p_parent = T_parent_child * p_child: the child's origin is at the translation.
  CHECK((camera.T_parent_child * Eigen::Vector3d::Zero()).isApprox(Eigen::Vector3d(1, 2, 3)));
  CHECK(camera.frame_id == "world");
}

TEST_CASE("core messages have bare names, the others are namespaced", "[messages]") {
  CHECK(Pose::kTypeName == "Pose");
  CHECK(is_core_message_name("DepthImage"));
  CHECK_FALSE(is_core_message_name("HeadingCommand"));
  CHECK(HeadingCommand::kTypeName == "motion.HeadingCommand");
  CHECK(testkit::TestNumber::kTypeName == "test.TestNumber");
  CHECK(is_namespaced_message_name("circle.CircleLap", "CircleLap"));
  CHECK(is_namespaced_message_name("my_lab.maps.Frontier", "Frontier"));
  CHECK_FALSE(is_namespaced_message_name("CircleLap", "CircleLap"));
  CHECK_FALSE(is_namespaced_message_name("circle.Lap", "CircleLap"));  // the struct's own name
  CHECK_FALSE(is_namespaced_message_name(".CircleLap", "CircleLap"));
  CHECK_FALSE(is_namespaced_message_name("Circle.CircleLap", "CircleLap"));
  CHECK(message_layout<Pose>() == "size " + std::to_string(sizeof(Pose)) + ", align " + std::to_string(alignof(Pose)));
}

TEST_CASE("one message name declared with two layouts is refused, naming both plugins", "[loader][messages]") {
  CHECK(load_error({kLayoutA}) == "loaded");
  CHECK(load_error({kLayoutB}) == "loaded");
  const std::string err = load_error({kLayoutA, kLayoutB});
  CHECK_THAT(err, Contains("message type 'test.Clash' is declared with two layouts: size 24, align 8 by library "
                           "'layout_a' ('" + kLayoutA.string() + "'), stage 'test.clash_source' output 'out'"));
  CHECK_THAT(err, Contains("and size 32, align 8 by library 'layout_b' ('" + kLayoutB.string() +
                           "'), stage 'test.clash_sink' input 'in'"));
  CHECK_THAT(err, Contains("rebuild both from one header"));

  SECTION("also when the libraries are indexed from manifests and loaded at graph build") {
    const fs::path d = test::temp_dir("layout_manifests");
    for (const fs::path& so : {kLayoutA, kLayoutB}) {
      fs::copy_file(so, d / so.filename());
      PluginRegistry::write_manifest(d / so.filename());
    }
    PluginRegistry r;
    r.load_search_path({d});
    REQUIRE(r.find("test.clash_source"));  // loads layout_a: nothing to compare yet
    CHECK_THROWS_WITH(r.find("test.clash_sink"),
                      Contains("message type 'test.Clash' is declared with two layouts") &&
                          Contains("library 'layout_a'") && Contains("library 'layout_b'"));
  }
}

TEST_CASE("a port whose core message layout differs from libaugplan's is refused", "[loader][messages]") {
  StageSpec s = StageSpec::of<Nothing>("x.pose_sink", "");
  s.inputs.push_back({"pose", "Pose", true, false, "", "size 8, align 8"});  // another Pose
  PluginRegistry r;
  CHECK_THROWS_WITH(r.add_builtin("stale", {s}),
                    Contains("message type 'Pose' is declared with two layouts: " + message_layout<Pose>() +
                             " by augplan's core messages") &&
                        Contains("size 8, align 8 by library 'stale'"));
}

TEST_CASE("a plugin-defined message with a bare name is refused at load", "[loader][messages]") {
  const fs::path lib = kBad / "bare_name/libaugplan_bad_bare_name.so";
  CHECK_THAT(load_error({lib}), Contains("stage type 'test.laps': output 'lap' has message type 'Lap', which is no "
                                         "core message: a plugin-defined message needs a namespaced name"));
}

TEST_CASE("typed ports record their message layout, any-type ports none", "[messages]") {
  const StageSpec s = StageSpec::of<Nothing>("x.ports", "")
                          .input<testkit::TestNumber>("in", "")
                          .any_input("any", "")
                          .output<Pose>("pose", "");
  CHECK(s.inputs[0].layout == message_layout<testkit::TestNumber>());
  CHECK(s.inputs[1].layout.empty());
  CHECK(s.outputs[0].layout == message_layout<Pose>());
  PluginRegistry r;
  CHECK_NOTHROW(r.add_builtin("ok", {s}));
}
