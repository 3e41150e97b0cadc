#include <cmath>
#include <limits>
#include "panels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "augplan/opencv_bridge.hpp"

namespace augplan::viz {

Colormap parse_colormap(const std::string& name) {
  if (name == "turbo") return Colormap::Turbo;
  if (name == "jet") return Colormap::Jet;
  if (name == "viridis") return Colormap::Viridis;
  if (name == "gray") return Colormap::Gray;
  throw std::invalid_argument("unknown colormap '" + name + "' (expected turbo, jet, viridis or gray)");
}

Image<std::uint8_t> colorize_depth(const Image<float>& depth, double lo, double hi, Colormap map) {
  const double span = hi > lo ? hi - lo : 1.0;
  cv::Mat gray(depth.height(), depth.width(), CV_8UC1);
  cv::Mat invalid(depth.height(), depth.width(), CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < depth.height(); ++v) {
    const float* d = depth.row(v);
    auto* g = gray.ptr<std::uint8_t>(v);
    auto* bad = invalid.ptr<std::uint8_t>(v);
    for (int u = 0; u < depth.width(); ++u) {
      const float z = d[u * depth.channels()];
      if (!(z > 0.0f) || !std::isfinite(z)) {
        g[u] = 0;
        bad[u] = 255;
        continue;
      }
      const double t = std::clamp((z - lo) / span, 0.0, 1.0);
      g[u] = static_cast<std::uint8_t>(std::lround(t * 255.0));
    }
  }
  cv::Mat colour;
  switch (map) {
    case Colormap::Turbo: cv::applyColorMap(gray, colour, cv::COLORMAP_TURBO); break;
    case Colormap::Jet: cv::applyColorMap(gray, colour, cv::COLORMAP_JET); break;
    case Colormap::Viridis: cv::applyColorMap(gray, colour, cv::COLORMAP_VIRIDIS); break;
    case Colormap::Gray: cv::cvtColor(gray, colour, cv::COLOR_GRAY2BGR); break;
  }
  colour.setTo(cv::Scalar(0, 0, 0), invalid);
  return to_image<std::uint8_t>(colour);
}

namespace {

void draw_label(cv::Mat& tile, const std::string& text, int row) {
  if (text.empty()) return;
  const double scale = std::max(0.4, tile.rows / 480.0 * 0.7);
  const int thickness = scale > 0.8 ? 2 : 1;
  int baseline = 0;
  const cv::Size sz = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline);
  const int pad = 4;
  const int y0 = pad + row * (sz.height + baseline + 2 * pad);
  // A dark box behind the text keeps it readable on any image.
  cv::rectangle(tile, cv::Rect(pad, y0, sz.width + 2 * pad, sz.height + baseline + pad) & cv::Rect(0, 0, tile.cols, tile.rows),
                cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(tile, text, cv::Point(2 * pad, y0 + sz.height + pad / 2), cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(255, 255, 255), thickness, cv::LINE_AA);
}

std::string range_text(double lo, double hi) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2g - %.2g m", lo, hi);
  return buf;
}

}  // namespace

Image<float> absolute_difference(const Image<float>& a, const Image<float>& b) {
  if (a.width() != b.width() || a.height() != b.height())
    throw std::invalid_argument("absolute_difference: images of different sizes");
  Image<float> out(a.width(), a.height(), 1, 0.0f);
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const float u = a.at(x, y), v = b.at(x, y);
      // A valid pixel with no error still has to be visible: the smallest positive float.
      if (u > 0 && v > 0 && std::isfinite(u) && std::isfinite(v))
        out.at(x, y) = std::max(std::abs(u - v), std::numeric_limits<float>::min());
    }
  return out;
}

Image<std::uint8_t> compose_panel(const std::vector<PanelTile>& tiles, int tile_w, int tile_h,
                                  const PanelOptions& o) {
  if (tiles.empty() || tile_w <= 0 || tile_h <= 0)
    throw std::invalid_argument("compose_panel: need at least one tile of positive size");
  Image<std::uint8_t> panel(static_cast<int>(tiles.size()) * tile_w, tile_h, 3);
  cv::Mat out = as_mat(panel);
  const cv::Size size(tile_w, tile_h);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    cv::Mat dst = out(cv::Rect(static_cast<int>(i) * tile_w, 0, tile_w, tile_h));
    const PanelTile& t = tiles[i];
    bool is_depth = false;
    double lo = o.min_depth, hi = o.max_depth;
    if (t.rgb && !t.rgb->empty()) {
      cv::Mat src = as_mat(*t.rgb);
      if (t.rgb->channels() == 1) cv::cvtColor(src, src, cv::COLOR_GRAY2BGR);
      if (src.size() == size) src.copyTo(dst);
      else cv::resize(src, dst, size, 0, 0, cv::INTER_LINEAR);
    } else if (t.depth && !t.depth->empty()) {
      const bool own = t.max_value > t.min_value;
      lo = own ? t.min_value : o.min_depth;
      hi = own ? t.max_value : o.max_depth;
      const Image<std::uint8_t> c = colorize_depth(*t.depth, lo, hi, o.colormap);
      const cv::Mat src = as_mat(c);
      if (src.size() == size) src.copyTo(dst);
      else cv::resize(src, dst, size, 0, 0, cv::INTER_NEAREST);
      is_depth = true;
    } else {
      dst.setTo(cv::Scalar(40, 40, 40));
      if (o.labels) draw_label(dst, "no data", 1);
    }
    if (o.labels) {
      draw_label(dst, t.label, 0);
      if (is_depth) draw_label(dst, range_text(lo, hi), 1);
    }
  }
  return panel;
}

}  // namespace augplan::viz
