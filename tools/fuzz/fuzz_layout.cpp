// libFuzzer target: arbitrary bytes as a layout file (docs/worlds.md) through the layout parser
// that builds the scene; the first byte picks the world seed (0 = canonical placement).
#include "augplan/sim/layout.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace augplan;
  const auto in = fuzz::split(data, size);
  fuzz::expect_errors([&] { (void)sim::parse_layout(std::string(in.rest), "fuzz.yaml", in.selector % 4, fuzz::scratch_dir()); });
  return 0;
}
