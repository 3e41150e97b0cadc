// libFuzzer target: arbitrary bytes as a sweep file (docs/sweeps.md) next to a valid pipeline,
// through the loader and the grid expansion (range/choice/glob included).
#include "fuzz_support.hpp"
#include "grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace augplan;
  static const bool pipeline_written = [] {
    fuzz::write_file("p.yaml", "vars: {a: 1, b: x}\nstages: {}\n");
    return true;
  }();
  (void)pipeline_written;
  const auto path = fuzz::write_file("sweep.yaml", std::string_view(reinterpret_cast<const char*>(data), size));
  fuzz::expect_errors([&] {
    sweep::Grid grid = sweep::load_sweep_file(path);
    sweep::resolve_seed(grid);
    (void)sweep::expand(grid, 10'000);
  });
  return 0;
}
