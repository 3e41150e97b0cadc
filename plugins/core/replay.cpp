// core.replay — plays back an .aprec recording.
#include <filesystem>
#include <fstream>

#include "augplan/codec.hpp"
#include "augplan/input_checks.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"
#include "core_stages.hpp"
#include "recording_format.hpp"

namespace augplan::core {
namespace {

constexpr AnyOutput kOut{"out"};

enum class Timing { Stamps, Ticks };

struct ReplayParams {
  std::string file;
  Timing timing = Timing::Stamps;
  bool loop = false;
};

const ParamSet<ReplayParams>& replay_params() {
  using P = ReplayParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("file", &P::file).as_path().describe("recording to play")
      .bind_choice("timing", &P::timing, {{"stamps", Timing::Stamps}, {"ticks", Timing::Ticks}})
      .describe("stamps: emit when the recorded time is reached; ticks: one packet per tick")
      .bind("loop", &P::loop).describe("start over at the end instead of ending");
  return set;
}

// Largest record payload accepted (a 16384^2 float image with confidence is ~2 GiB).
constexpr std::uint64_t kMaxRecordBytes = std::uint64_t{1} << 32;

/// The header of the recording at `path` and its message type, which must be recordable.
std::string open_recording(std::ifstream& in, const std::string& path) {
  std::string type = read_recording_header(in, path);
  if (!is_recordable(type))
    throw std::runtime_error(path + ": recording holds unknown message type '" + type +
                             "' (expected a type that core.recorder writes)");
  return type;
}

class Replay final : public Stage {
 public:
  explicit Replay(StageContext& ctx) : Replay(replay_params().read(ctx.params())) {}

  void process(Io& io) override {
    if (!pending_ && !read_next()) {
      io.end_of_stream();
      return;
    }
    if (by_stamp_) {
      // Emit when the recording's clock (relative to its first packet) has been reached.
      if (!t0_) t0_ = pending_->stamp - io.time();
      if (pending_->stamp - *t0_ > io.time() + 1e-9) return;
    }
    kOut.emit(io, std::move(pending_));
    pending_.reset();
  }

 private:
  explicit Replay(const ReplayParams& p) : path_(p.file), by_stamp_(p.timing == Timing::Stamps), loop_(p.loop) {
    open();
  }

  void open() {
    in_ = std::ifstream(path_, std::ios::binary);
    type_ = open_recording(in_, path_);
    std::error_code ec;
    size_ = std::filesystem::file_size(path_, ec);
    if (ec) throw std::runtime_error(path_ + ": cannot read the size of the recording");
    record_ = 0;
  }
  bool read_next() {
    std::int64_t tick = 0;
    std::uint64_t n = 0;
    in_.read(reinterpret_cast<char*>(&tick), sizeof tick);
    if (in_.eof() && in_.gcount() == 0) {
      if (loop_ && read_any_) return reopen();
      return false;
    }
    if (!in_)
      throw std::runtime_error(path_ + ": record " + std::to_string(record_) +
                               ": truncated record header (the file ends inside the tick)");
    const std::string record = "record " + std::to_string(record_) + " (tick " + std::to_string(tick) + ")";
    in_.read(reinterpret_cast<char*>(&n), sizeof n);
    if (!in_) throw std::runtime_error(path_ + ": " + record + ": truncated record header (the file ends inside the length)");
    // The length is checked against the bytes the file has left before the payload is allocated.
    const auto pos = static_cast<std::uint64_t>(in_.tellg());
    check_count(static_cast<long double>(n), kMaxRecordBytes, InputSource{path_, 0, record + ": truncated record: payload length"}, 1,
                size_ > pos ? size_ - pos : 0);
    std::string payload(n, '\0');
    in_.read(payload.data(), static_cast<std::streamsize>(n));
    if (!in_) throw std::runtime_error(path_ + ": " + record + ": truncated record");
    try {
      pending_ = decode_message(type_, payload);
    } catch (const std::exception& e) {
      throw std::runtime_error(path_ + ": " + record + ": " + type_ + ": " + e.what());
    }
    ++record_;
    read_any_ = true;
    return true;
  }
  bool reopen() {
    open();
    t0_.reset();
    read_any_ = false;
    return read_next();
  }

  std::string path_;
  bool by_stamp_;
  bool loop_;
  std::ifstream in_;
  std::string type_;
  std::uint64_t size_ = 0;    // bytes in the file
  std::uint64_t record_ = 0;  // index of the next record
  std::shared_ptr<const Message> pending_;
  std::optional<double> t0_;
  bool read_any_ = false;
};

}  // namespace

StageSpec replay_spec() {
  StageSpec s = StageSpec::of<Replay>(
      "core.replay",
      "Plays back an .aprec recording made by core.recorder. The output type is the "
      "recorded type, known when the pipeline is validated.");
  s.outputs = {kOut.declare("the recorded packets")};
  add_params(s, replay_params());
  return s.checked_by([](const Params& p, PortTypes& types) {
    const std::string file = replay_params().read(p).file;
    std::ifstream in(file, std::ios::binary);
    try {
      types.outputs[std::string(kOut.name())] = open_recording(in, file);
    } catch (const std::exception& e) {
      throw ParamError("file", e.what());
    }
  });
}

}  // namespace augplan::core
