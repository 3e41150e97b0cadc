// Libraries that the loader must refuse; which one is chosen by a compile definition.
#include "augplan/plugin.hpp"

#if defined(BAD_NOT_A_PLUGIN)
extern "C" __attribute__((visibility("default"))) int some_unrelated_function() { return 42; }

#elif defined(BAD_ABI_MISMATCH)
static void register_nothing(augplan::Registry&) {}
extern "C" __attribute__((visibility("default"))) const augplan::PluginDescriptor* augplan_plugin_entry() {
  static const augplan::PluginDescriptor d{augplan::kPluginMagic, 999, "0.1.0", "abi_mismatch", "1.0.0",
                                           &register_nothing};
  return &d;
}

#elif defined(BAD_FRAMEWORK_MISMATCH)
static void register_nothing(augplan::Registry&) {}
extern "C" __attribute__((visibility("default"))) const augplan::PluginDescriptor* augplan_plugin_entry() {
  static const augplan::PluginDescriptor d{augplan::kPluginMagic, augplan::kPluginAbiVersion, "9.3.0",
                                           "framework_mismatch", "1.0.0", &register_nothing};
  return &d;
}

#elif defined(BAD_MISSING_SYMBOL)
// Declared but defined nowhere: dlopen(RTLD_NOW) must fail with "undefined symbol".
extern "C" int augplan_symbol_that_does_not_exist(int);
extern "C" __attribute__((visibility("default"))) int call_it(int x) {
  return augplan_symbol_that_does_not_exist(x);
}
AUGPLAN_PLUGIN("missing_symbol", "1.0.0") {}

#elif defined(BAD_DUPLICATE)
namespace {
class Dummy final : public augplan::Stage {
 public:
  explicit Dummy(augplan::StageContext&) {}
  void process(augplan::Io&) override {}
};
}  // namespace
AUGPLAN_PLUGIN("duplicate_types", "1.0.0") {
  registry.add(augplan::StageSpec::of<Dummy>("test.counter", "clashes with augplan_testkit"));
}

#elif defined(BAD_LAYOUT_A) || defined(BAD_LAYOUT_B)
// Two libraries built from different definitions of one message name: each alone loads, both
// together are refused (one layout per name, augplan/message.hpp).
namespace {
struct Clash : augplan::Message {
  AUGPLAN_MESSAGE_NAMED(Clash, "test.Clash")
  double value = 0.0;
#if defined(BAD_LAYOUT_B)
  double added_field = 0.0;  // the "newer" definition
#endif
};
class Dummy final : public augplan::Stage {
 public:
  explicit Dummy(augplan::StageContext&) {}
  void process(augplan::Io&) override {}
};
}  // namespace
#if defined(BAD_LAYOUT_A)
AUGPLAN_PLUGIN("layout_a", "1.0.0") {
  registry.add(augplan::StageSpec::of<Dummy>("test.clash_source", "emits test.Clash").output<Clash>("out", ""));
}
#else
AUGPLAN_PLUGIN("layout_b", "1.0.0") {
  registry.add(augplan::StageSpec::of<Dummy>("test.clash_sink", "reads test.Clash").input<Clash>("in", ""));
}
#endif

#elif defined(BAD_BARE_NAME)
// A plugin message with a bare name written by hand (AUGPLAN_MESSAGE would not compile): refused.
namespace {
struct Lap : augplan::Message {
  static constexpr std::string_view kTypeName = "Lap";
  std::string_view type_name() const override { return kTypeName; }
};
class Dummy final : public augplan::Stage {
 public:
  explicit Dummy(augplan::StageContext&) {}
  void process(augplan::Io&) override {}
};
}  // namespace
AUGPLAN_PLUGIN("bare_name", "1.0.0") {
  registry.add(augplan::StageSpec::of<Dummy>("test.laps", "emits a bare-named message").output<Lap>("lap", ""));
}
#endif
