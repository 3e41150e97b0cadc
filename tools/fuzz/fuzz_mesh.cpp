// libFuzzer target: arbitrary bytes as an OBJ (even first byte) or PLY (odd) mesh file.
#include "augplan/sim/mesh_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace augplan;
  const auto in = fuzz::split(data, size);
  const auto path = fuzz::write_file(in.selector % 2 ? "mesh.ply" : "mesh.obj", in.rest);
  fuzz::expect_errors([&] { (void)sim::load_mesh(path); });
  return 0;
}
