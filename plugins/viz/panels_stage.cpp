#include "panels_stage.hpp"

#include <spdlog/logger.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "augplan/messages.hpp"
#include "augplan/opencv_bridge.hpp"
#include "augplan/runtime/runner.hpp"
#include "panels.hpp"

namespace augplan::viz {
namespace {

constexpr const char* kPorts[] = {"rgb", "depth", "depth2", "depth3", "depth4"};

std::string label_of(const std::string& port, const std::vector<std::string>& labels) {
  for (int i = 0; i < 5; ++i)
    if (port == kPorts[i]) return i < static_cast<int>(labels.size()) ? labels[i] : port;
  return port;
}

class Panels final : public Stage {
 public:
  explicit Panels(StageContext& ctx)
      : ctx_(ctx), folder_(ctx.params().str("folder")), prefix_(ctx.params().str("prefix")),
        every_n_(ctx.params().integer("every_n")) {
    const Params& p = ctx.params();
    options_.min_depth = p.real("min_depth");
    options_.max_depth = p.real("max_depth");
    options_.colormap = parse_colormap(p.str("colormap"));
    options_.labels = p.boolean("show_labels");
    const auto& labels = p.get<std::vector<std::string>>("labels");
    const auto& connected = ctx.port_types().inputs;
    // Tiles in port order; only connected ports get a tile. Labels are given in the same order
    // over all five ports (rgb, depth, depth2, depth3, depth4).
    const char* ports[] = {"rgb", "depth", "depth2", "depth3", "depth4"};
    for (int i = 0; i < 5; ++i) {
      if (i != 1 && !connected.count(ports[i])) continue;
      ports_.push_back(ports[i]);
      labels_.push_back(i < static_cast<int>(labels.size()) ? labels[i] : ports[i]);
    }
    const auto& error = p.get<std::vector<std::string>>("error");
    if (!error.empty()) {
      error_ = {error[0], error[1]};
      error_label_ = "|" + label_of(error[0], labels) + " - " + label_of(error[1], labels) + "|";
      max_error_ = p.real("max_error");
    }
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    if (ec) throw ParamError("folder", "cannot create " + folder_ + ": " + ec.message());
  }

  void process(Io& io) override {
    const std::int64_t call = calls_++;
    if (call % every_n_ != 0) return;
    const auto depth = io.input<DepthImage>("depth");
    std::vector<std::shared_ptr<const Message>> keep;  // holds packets while tiles point into them
    std::vector<PanelTile> tiles;
    for (std::size_t i = 0; i < ports_.size(); ++i) {
      PanelTile t;
      t.label = labels_[i];
      if (ports_[i] == "rgb") {
        if (auto rgb = io.input<RgbImage>("rgb")) {
          t.rgb = &rgb->image;
          keep.push_back(rgb);
        }
      } else if (auto d = io.input<DepthImage>(ports_[i])) {
        t.depth = &d->depth;
        keep.push_back(d);
      }
      tiles.push_back(t);
    }
    Image<float> error;  // outlives `tiles`, which points into it
    if (!error_.first.empty()) {
      PanelTile t;
      t.label = error_label_;
      t.min_value = 0.0;
      t.max_value = max_error_;
      auto a = io.input<DepthImage>(error_.first), b = io.input<DepthImage>(error_.second);
      if (a && b && a->depth.width() == b->depth.width() && a->depth.height() == b->depth.height()) {
        error = absolute_difference(a->depth, b->depth);
        t.depth = &error;
      }
      tiles.push_back(t);
    }
    const Image<std::uint8_t> panel = compose_panel(tiles, depth->depth.width(), depth->depth.height(), options_);
    std::vector<uchar> png;
    if (!cv::imencode(".png", as_mat(panel), png, {cv::IMWRITE_PNG_COMPRESSION, 3}))
      throw std::runtime_error("PNG encoding of the panel failed");
    char name[64];
    std::snprintf(name, sizeof name, "_%06lld.png", static_cast<long long>(io.tick()));
    write_file_atomically(std::filesystem::path(folder_) / (prefix_ + name), std::string(png.begin(), png.end()));
    ++written_;
  }

  void finish() override { ctx_.log().info("wrote {} panels to {}", written_, folder_); }

 private:
  StageContext& ctx_;
  std::string folder_, prefix_;
  std::int64_t every_n_;
  PanelOptions options_;
  std::vector<std::string> ports_, labels_;
  std::pair<std::string, std::string> error_;  // ports of the error tile (empty: none)
  std::string error_label_;
  double max_error_ = 1.0;
  std::int64_t calls_ = 0, written_ = 0;
};

}  // namespace

StageSpec panels_spec() {
  auto s = StageSpec::of<Panels>(
      "viz.panels",
      "Writes qualitative panels as PNG: RGB | depth (colour-mapped over a fixed range, invalid black) | "
      "further depth images side by side, one file per every_n-th frame, named by tick.");
  s.optional_input<RgbImage>("rgb", "colour image (first tile)")
      .input<DepthImage>("depth", "depth in metres; sets the tile size")
      .optional_input<DepthImage>("depth2", "another depth image (e.g. augmented)")
      .optional_input<DepthImage>("depth3", "another depth image")
      .optional_input<DepthImage>("depth4", "another depth image")
      .param(ParamSpec::output_path("folder", "panels").describe("output folder (created)"))
      .param(ParamSpec::string("prefix", "panel").describe("file name prefix"))
      .param(ParamSpec::integer("every_n", 1).at_least(1).describe("write every n-th frame the stage receives"))
      .param(ParamSpec::real("min_depth", 0.0).at_least(0).in("m").describe("depth at the low end of the colormap"))
      .param(ParamSpec::real("max_depth", 5.0).at_least(0).in("m").describe("depth at the high end of the colormap"))
      .param(ParamSpec::string("colormap", "turbo").one_of({"turbo", "jet", "viridis", "gray"})
                 .describe("colormap for depth tiles"))
      .param(ParamSpec::strings("labels", {"rgb", "depth", "depth2", "depth3", "depth4"})
                 .describe("tile labels in port order rgb, depth, depth2, depth3, depth4"))
      .param(ParamSpec::boolean("show_labels", true).describe("draw labels and the depth range on the tiles"))
      .param(ParamSpec::strings("error", {}).describe(
          "two depth ports [a, b] (e.g. [depth2, depth3]): append a tile of |a - b| where both are valid"))
      .param(ParamSpec::real("max_error", 1.0).at_least(1e-6).in("m").describe("top of the error tile's colormap"))
      .checked_by([](const Params& p, PortTypes& ports) {
        const auto& error = p.get<std::vector<std::string>>("error");
        if (!error.empty()) {
          if (error.size() != 2) throw ParamError("error", "expected two depth ports [a, b]");
          for (const auto& e : error)
            if (e != "depth" && e != "depth2" && e != "depth3" && e != "depth4")
              throw ParamError("error", "'" + e + "' is not a depth port (depth, depth2, depth3, depth4)");
          for (const auto& e : error)
            if (!ports.inputs.count(e)) throw ParamError("error", "port '" + e + "' is not connected");
        }
        if (!(p.real("max_depth") > p.real("min_depth")))
          throw ParamError("max_depth", "must be greater than min_depth");
        if (p.get<std::vector<std::string>>("labels").size() > 5)
          throw ParamError("labels", "at most 5 labels (rgb, depth, depth2, depth3, depth4)");
      });
  return s;
}

}  // namespace augplan::viz
