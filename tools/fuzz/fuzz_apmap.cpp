// libFuzzer target: arbitrary bytes as a .apmap map file, through the validation-time structure
// check and the full load (both must refuse what the other refuses, without crashing).
#include "augplan/maps/map_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace augplan;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const auto path = fuzz::write_file("map.apmap", bytes);
  fuzz::expect_errors([&] { maps::check_map_file(path); });
  fuzz::expect_errors([&] { (void)maps::deserialize_map(std::string(bytes), "map.apmap"); });
  return 0;
}
