// core.recorder — writes every packet of one stream to an .aprec file.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>

#include "augplan/codec.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"
#include "core_stages.hpp"
#include "recording_format.hpp"

namespace augplan::core {
namespace {

constexpr AnyInput kIn{"in"};

struct RecorderParams {
  std::string file = "recording.aprec";
};

const ParamSet<RecorderParams>& recorder_params() {
  static const ParamSet<RecorderParams> set = ParamSet<RecorderParams>()
      .bind("file", &RecorderParams::file).as_output_path()
      .describe("recording to write; relative to --output-dir");
  return set;
}

class Recorder final : public Stage {
 public:
  explicit Recorder(StageContext& ctx)
      : ctx_(ctx), path_(recorder_params().read(ctx.params()).file), tmp_(path_ + ".partial") {
    std::filesystem::create_directories(std::filesystem::path(path_).parent_path());
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw ParamError("file", "cannot write " + tmp_);
    const std::string& type = ctx.port_types().inputs.at(std::string(kIn.name()));
    out_.write(kRecordingMagic, 8);
    const std::uint64_t n = type.size();
    out_.write(reinterpret_cast<const char*>(&n), sizeof n);
    out_.write(type.data(), static_cast<std::streamsize>(n));
  }

  void process(Io& io) override {
    auto msg = kIn(io);
    buffer_.clear();
    encode_message(*msg, buffer_);
    const std::int64_t tick = io.tick();
    const std::uint64_t n = buffer_.size();
    out_.write(reinterpret_cast<const char*>(&tick), sizeof tick);
    out_.write(reinterpret_cast<const char*>(&n), sizeof n);
    out_.write(buffer_.data(), static_cast<std::streamsize>(n));
    if (!out_) throw std::runtime_error("write failed: " + tmp_);
    ++count_;
  }

  // The file appears under its final name only when complete (atomic rename).
  void finish() override {
    out_.close();
    std::filesystem::rename(tmp_, path_);
    ctx_.log().info("recorded {} packets to {}", count_, path_);
  }

 private:
  StageContext& ctx_;
  std::string path_, tmp_;
  std::ofstream out_;
  std::string buffer_;
  std::int64_t count_ = 0;
};

}  // namespace

StageSpec recorder_spec() {
  StageSpec s = StageSpec::of<Recorder>(
      "core.recorder",
      "Writes every packet of its input stream to an .aprec recording (replay it with "
      "core.replay). The file is written under a temporary name and renamed when the run "
      "ends, so a recording that exists is complete.");
  s.inputs = {kIn.declare("packets to record (any recordable message type)")};
  add_params(s, recorder_params());
  return s.checked_by([](const Params&, PortTypes& types) {
    const std::string& t = types.inputs.at(std::string(kIn.name()));
    if (!is_recordable(t))
      throw std::invalid_argument("core.recorder cannot record messages of type " + t +
                                  " (handles to live objects have no file form)");
  });
}

}  // namespace augplan::core
