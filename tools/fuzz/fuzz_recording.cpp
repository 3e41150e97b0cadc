// libFuzzer target: arbitrary bytes as an .aprec header (first byte odd) or as the payload of
// one recorded message (first byte even: the type is picked by the second byte) through the codec.
#include <fstream>
#include <vector>

#include "../../plugins/core/recording_format.hpp"
#include "augplan/codec.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace augplan;
  const auto in = fuzz::split(data, size);
  if (in.selector % 2) {
    const auto path = fuzz::write_file("rec.aprec", in.rest);
    std::ifstream f(path, std::ios::binary);
    fuzz::expect_errors([&] { (void)core::read_recording_header(f, path.string()); });
    return 0;
  }
  static const std::vector<const char*> types = {"Pose", "DepthImage", "RgbImage", "CameraInfo", "Goal",
                                                 "Path", "Trajectory", "Metrics", "VehicleState", "LabelImage", "PointCloud"};
  if (in.rest.empty()) return 0;
  const char* type = types[static_cast<std::uint8_t>(in.rest[0]) % types.size()];
  fuzz::expect_errors([&] { (void)decode_message(type, in.rest.substr(1)); });
  return 0;
}
