// io.pcd_writer — writes each incoming point cloud to a binary PCD file.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"
#include "pcd_io.hpp"
#include "sensor_stages.hpp"

namespace augplan::sensors {
namespace {

constexpr Input<PointCloud> kCloud{"cloud"};

enum class PcdFrame { Sensor, World };

struct PcdWriterParams {
  std::string folder = "pcd";  // resolved against --output-dir by the runtime
  std::string prefix = "cloud_";
  PcdFrame frame = PcdFrame::Sensor;
  std::int64_t every = 1;
};

const ParamSet<PcdWriterParams>& pcd_writer_params() {
  using P = PcdWriterParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("folder", &P::folder).as_output_path().describe("output folder (created)")
      .bind("prefix", &P::prefix).describe("file name prefix")
      .bind_choice("frame", &P::frame, {{"sensor", PcdFrame::Sensor}, {"world", PcdFrame::World}})
      .describe("sensor: points as given, VIEWPOINT = T_world_sensor; world: points transformed to the world frame")
      .bind("every", &P::every).at_least(1).describe("write every n-th cloud");
  return set;
}

class PcdWriter final : public Stage {
 public:
  explicit PcdWriter(StageContext& ctx) : params_(pcd_writer_params().read(ctx.params())), folder_(params_.folder) {
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    if (ec) throw ParamError("folder", "cannot create folder " + folder_.string() + ": " + ec.message());
  }

  void process(Io& io) override {
    auto cloud = kCloud(io);
    if (received_++ % params_.every != 0) return;
    char name[32];
    std::snprintf(name, sizeof name, "%06lld.pcd", static_cast<long long>(written_++));
    write_pcd_binary(*cloud, folder_ / (params_.prefix + name), params_.frame == PcdFrame::World);
  }

 private:
  PcdWriterParams params_;
  std::filesystem::path folder_;
  std::int64_t received_ = 0;
  std::int64_t written_ = 0;
};

}  // namespace

StageSpec pcd_writer_spec() {
  StageSpec s = StageSpec::of<PcdWriter>(
      "io.pcd_writer",
      "Writes every n-th incoming point cloud as a binary PCD file <folder>/<prefix>NNNNNN.pcd "
      "(x y z intensity; x y z rgb for coloured clouds without intensities).");
  s.inputs = {kCloud.declare("clouds to write")};
  add_params(s, pcd_writer_params());
  return s;
}

}  // namespace augplan::sensors
