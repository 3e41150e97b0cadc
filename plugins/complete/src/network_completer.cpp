#include "augplan/complete/network_completer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "augplan/opencv_bridge.hpp"
#include "augplan/complete/nearest_fill.hpp"

namespace augplan::complete {

namespace {

std::string shape_str(const cv::Mat& m) {
  std::ostringstream s;
  s << "[";
  for (int i = 0; i < m.dims; ++i) s << (i ? ", " : "") << m.size[i];
  s << "]";
  return s.str();
}

// First line of an OpenCV exception message, without the file/function prefix noise.
std::string cv_reason(const cv::Exception& e) {
  std::string m = e.err.empty() ? e.what() : e.err;
  if (auto nl = m.find('\n'); nl != std::string::npos) m.resize(nl);
  return m;
}

// OpenCV DNN prints its own "[ERROR:0@...]" lines (e.g. for a shape mismatch) before it throws;
// the ModelError we make of the exception says it with the file names, so its log is silenced
// while a model is loaded or run. The level is process-wide: the first guard saves it and the
// last one restores it, so that overlapping guards of concurrent stages do not leave it silent.
class QuietOpenCv {
 public:
  QuietOpenCv() {
    std::lock_guard<std::mutex> lock(mutex());
    if (count()++ == 0) saved() = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  }
  ~QuietOpenCv() {
    std::lock_guard<std::mutex> lock(mutex());
    if (--count() == 0) cv::utils::logging::setLogLevel(saved());
  }
  QuietOpenCv(const QuietOpenCv&) = delete;
  QuietOpenCv& operator=(const QuietOpenCv&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& count() {
    static int n = 0;
    return n;
  }
  static cv::utils::logging::LogLevel& saved() {
    static cv::utils::logging::LogLevel l = cv::utils::logging::LOG_LEVEL_WARNING;
    return l;
  }
};

// NaN/inf values in a float plane (a network's output).
std::size_t count_non_finite(const cv::Mat& m) {
  std::size_t n = 0;
  for (int y = 0; y < m.rows; ++y) {
    const float* p = m.ptr<float>(y);
    for (int x = 0; x < m.cols; ++x) n += !std::isfinite(p[x]);
  }
  return n;
}

// The sparse depth at 1/f: each f x f cell (clipped at the border) keeps its nearest valid
// sample, 0 where it has none; so every cell with a measurement keeps one, and where an edge
// mixes depths the nearer surface - the one a planner must not fly into - wins.
Image<float> nearest_valid_pool(const Image<float>& sparse, int f) {
  const int W = sparse.width(), H = sparse.height();
  const int w = (W + f - 1) / f, h = (H + f - 1) / f;
  Image<float> out(w, h);
  for (int y = 0; y < H; ++y) {
    const float* s = &sparse.at(0, y);
    float* o = &out.at(0, y / f);
    // Cell by cell (no division per pixel): the same pixels in the same order.
    for (int x0 = 0; x0 < W; x0 += f, ++o)
      for (int x = x0; x < std::min(x0 + f, W); ++x) {
        const float v = s[x];
        if (v > 0.0f && std::isfinite(v) && (*o == 0.0f || v < *o)) *o = v;
      }
  }
  return out;
}

}  // namespace

struct NetworkCompleter::Impl {
  cv::dnn::Net net;
  std::vector<std::string> out_names;  // depth first, then scale
  cv::Mat blob;                        // 1 x C x H x W input, reused
};

NetworkCompleter::NetworkCompleter(ModelCard card) : card_(std::move(card)), impl_(std::make_unique<Impl>()) {
  const std::string model = card_.model_path.string();
  std::error_code ec;
  if (!std::filesystem::exists(card_.model_path, ec)) throw ModelError("ONNX model '" + model + "' not found");
  if (std::filesystem::is_directory(card_.model_path, ec))
    throw ModelError("ONNX model '" + model + "' is a folder, expected an ONNX file");
  const QuietOpenCv quiet;
  try {
    impl_->net = cv::dnn::readNetFromONNX(model);
  } catch (const cv::Exception& e) {
    throw ModelError("cannot load ONNX model '" + model + "' (not a valid ONNX file, or an operator OpenCV " +
                     CV_VERSION + " does not support): " + cv_reason(e));
  }
  if (impl_->net.empty()) throw ModelError("cannot load ONNX model '" + model + "': OpenCV returned an empty network");
  impl_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  impl_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);

  const std::vector<std::string> unconnected = impl_->net.getUnconnectedOutLayersNames();
  const int want = card_.output_count();
  if (!card_.depth_output.empty()) {
    impl_->out_names.push_back(card_.depth_output);
    if (card_.has_laplace_scale) impl_->out_names.push_back(card_.scale_output);
    for (const auto& n : impl_->out_names)
      if (std::find(unconnected.begin(), unconnected.end(), n) == unconnected.end()) {
        std::string list;
        for (const auto& u : unconnected) list += (list.empty() ? "'" : ", '") + u + "'";
        throw ModelError("model '" + model + "' has no output named '" + n + "' (card '" + card_.card_path.string() +
                         "'); its outputs are " + list);
      }
  } else {
    if (static_cast<int>(unconnected.size()) != want)
      throw ModelError("model '" + model + "' has " + std::to_string(unconnected.size()) + " output(s), the card '" +
                       card_.card_path.string() + "' declares " + std::to_string(want) +
                       (card_.has_laplace_scale ? " (depth, laplace_scale)" : " (depth)"));
    impl_->out_names = unconnected;
  }

  // Dry run on zeros: catches channel-count and shape mismatches before the first frame.
  const int sz[] = {1, static_cast<int>(card_.channels.size()), card_.height, card_.width};
  impl_->blob = cv::Mat(4, sz, CV_32F, cv::Scalar(0));
  std::vector<cv::Mat> outs;
  try {
    impl_->net.setInput(impl_->blob, card_.input_name);
    impl_->net.forward(outs, impl_->out_names);
  } catch (const cv::Exception& e) {
    throw ModelError("dry run of model '" + model + "' on a 1x" + std::to_string(card_.channels.size()) + "x" +
                     std::to_string(card_.height) + "x" + std::to_string(card_.width) + " input (from card '" +
                     card_.card_path.string() + "') failed: " + cv_reason(e));
  }
  const char* what[] = {"depth", "laplace_scale"};
  for (std::size_t i = 0; i < outs.size(); ++i) {
    const cv::Mat& o = outs[i];
    const bool ok = o.dims == 4 && o.size[0] == 1 && o.size[1] == 1 && o.size[2] == card_.height &&
                    o.size[3] == card_.width;
    if (!ok)
      throw ModelError("model '" + model + "': output '" + impl_->out_names[i] + "' (" + what[i] + ") has shape " +
                       shape_str(o) + ", the card '" + card_.card_path.string() + "' expects [1, 1, " +
                       std::to_string(card_.height) + ", " + std::to_string(card_.width) + "]");
  }
  // A model whose depth is NaN/inf everywhere even on this input is broken (e.g. bad weights).
  const cv::Mat d0(card_.height, card_.width, CV_32F, outs[0].ptr<float>());
  if (count_non_finite(d0) == d0.total())
    throw ModelError("dry run of model '" + model + "' (card '" + card_.card_path.string() +
                     "'): every depth output is NaN or infinite; expected finite depth");
}

NetworkCompleter::~NetworkCompleter() = default;

NetworkOutput NetworkCompleter::run(const Image<std::uint8_t>& bgr, const Image<float>& sparse, bool keep_measured) {
  RunOptions opt;
  opt.keep_measured = keep_measured;
  return run(&bgr, sparse, opt);
}

NetworkOutput NetworkCompleter::run(const Image<std::uint8_t>* bgr_in, const Image<float>& sparse, const RunOptions& opt) {
  const int W = card_.width, H = card_.height;
  const int f = opt.downscale == 0 ? card_.downscale : opt.downscale;
  const bool keep_measured = opt.keep_measured;
  if (f < 1) throw std::invalid_argument("complete.network: downscale " + std::to_string(f) + ": expected >= 1 (0 = the card's)");
  // Without colour the image is never read, so neither its size nor its presence matters.
  const bool needs_colour = opt.use_colour && card_.has_colour_channels();
  const Image<std::uint8_t>* bgr = needs_colour ? bgr_in : nullptr;
  if (needs_colour && !bgr) throw std::invalid_argument("complete.network: no colour image given (rgb)");
  if (bgr && bgr->channels() != 3) throw std::invalid_argument("complete.network: rgb must have 3 channels (BGR)");
  const bool rgb_fits = !bgr || (bgr->width() == W && bgr->height() == H);
  const bool depth_fits = sparse.width() == W && sparse.height() == H;
  const auto frame_size = [&] {
    return (bgr ? "rgb " + std::to_string(bgr->width()) + "x" + std::to_string(bgr->height()) + ", " : std::string()) +
           "depth " + std::to_string(sparse.width()) + "x" + std::to_string(sparse.height()) + "; the model takes " +
           std::to_string(W) + "x" + std::to_string(H);
  };
  if (f > 1 && (!rgb_fits || !depth_fits))
    throw std::invalid_argument("complete.network: input is " + frame_size() + ", and downscale " + std::to_string(f) +
                                " needs frames at the model's size");
  if ((!rgb_fits || !depth_fits) && !card_.resize_on_mismatch)
    throw std::invalid_argument("complete.network: input is " + frame_size() + " and resizing is off (on_size_mismatch: reject)");

  // The model's input: w x h of data (the card's size, or 1/f of it), padded to wm x hm.
  const int w = (W + f - 1) / f, h = (H + f - 1) / f;
  const int mult = f > 1 ? std::max(1, card_.multiple_of) : 1;
  const int wm = (w + mult - 1) / mult * mult, hm = (h + mult - 1) / mult * mult;
  cv::Mat colour;
  if (bgr) {
    colour = as_mat(*bgr);
    if (!rgb_fits) cv::resize(colour, colour, cv::Size(W, H), 0, 0, cv::INTER_AREA);
    else if (f > 1) cv::resize(colour, colour, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  }
  Image<float> sp_small;
  const Image<float>* sp = &sparse;
  if (!depth_fits) {
    // Nearest-neighbour: never mixes valid depth with invalid zeros.
    sp_small = Image<float>(W, H);
    cv::Mat dst = as_mat(sp_small);
    cv::resize(as_mat(sparse), dst, cv::Size(W, H), 0, 0, cv::INTER_NEAREST);
    sp = &sp_small;
  } else if (f > 1) {
    sp_small = nearest_valid_pool(sparse, f);
    sp = &sp_small;
  }
  Image<float> prior;
  const bool need_prior = std::any_of(card_.channels.begin(), card_.channels.end(),
                                      [](const ChannelSpec& c) { return c.source == ChannelSource::PriorNearest; });
  if (need_prior) prior = nearest_fill(*sp).depth;

  cv::Mat grey;
  const std::size_t plane = static_cast<std::size_t>(wm) * hm;
  if (impl_->blob.size[2] != hm || impl_->blob.size[3] != wm) {
    const int sz[] = {1, static_cast<int>(card_.channels.size()), hm, wm};
    impl_->blob = cv::Mat(4, sz, CV_32F);
  }
  // The data rows sit in the middle, the padding rows repeat the first and last of them (below):
  // measured on 4 validation worlds x 10 views at downscale 2, zero rows at the bottom gave
  // RMSE 1.18 m, zero rows split top/bottom 1.10, repeated rows 1.04 (full size: 0.95).
  const int ox = (wm - w) / 2, oy = (hm - h) / 2;
  float* blob = impl_->blob.ptr<float>();
  for (std::size_t c = 0; c < card_.channels.size(); ++c) {
    const ChannelSpec& ch = card_.channels[c];
    float* dst = blob + c * plane;
    const float a = static_cast<float>(ch.scale / ch.std), b = static_cast<float>(-ch.mean / ch.std);
    const bool colour_channel = ch.source == ChannelSource::Red || ch.source == ChannelSource::Green ||
                                ch.source == ChannelSource::Blue || ch.source == ChannelSource::Grey;
    if (colour_channel && !bgr) {
      // The channel's mean: exactly 0 after normalisation, what colour dropout fed in training.
      std::fill(dst, dst + plane, 0.0f);
      continue;
    }
    switch (ch.source) {
      case ChannelSource::Red:
      case ChannelSource::Green:
      case ChannelSource::Blue: {
        const int k = ch.source == ChannelSource::Blue ? 0 : ch.source == ChannelSource::Green ? 1 : 2;
        for (int y = 0; y < h; ++y) {
          const std::uint8_t* s = colour.ptr<std::uint8_t>(y);
          for (int x = 0; x < w; ++x) dst[(y + oy) * wm + ox + x] = a * s[3 * x + k] + b;
        }
        break;
      }
      case ChannelSource::Grey: {
        if (grey.empty()) cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
        for (int y = 0; y < h; ++y) {
          const std::uint8_t* s = grey.ptr<std::uint8_t>(y);
          for (int x = 0; x < w; ++x) dst[(y + oy) * wm + ox + x] = a * s[x] + b;
        }
        break;
      }
      case ChannelSource::SparseDepth:
      case ChannelSource::ValidMask:
      case ChannelSource::PriorNearest: {
        const float* s = ch.source == ChannelSource::PriorNearest ? prior.data() : sp->data();
        const bool mask = ch.source == ChannelSource::ValidMask;
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            float v = s[static_cast<std::size_t>(y) * w + x];
            if (!(v > 0.0f && std::isfinite(v))) v = 0.0f;
            else if (mask) v = 1.0f;
            dst[(y + oy) * wm + ox + x] = a * v + b;
          }
        break;
      }
    }
  }
  if (wm > w || hm > h) {
    for (std::size_t c = 0; c < card_.channels.size(); ++c) {
      float* dst = blob + c * plane;
      for (int y = oy; y < oy + h; ++y) {
        float* row = dst + static_cast<std::size_t>(y) * wm;
        std::fill(row, row + ox, row[ox]);
        std::fill(row + ox + w, row + wm, row[ox + w - 1]);
      }
      for (int y = 0; y < oy; ++y) std::copy(dst + oy * wm, dst + (oy + 1) * wm, dst + y * wm);
      for (int y = oy + h; y < hm; ++y) std::copy(dst + (oy + h - 1) * wm, dst + (oy + h) * wm, dst + y * wm);
    }
  }
  // One forward pass on the blob as it is now, its outputs checked against the padded size.
  const auto forward = [&](const char* frame) {
    std::vector<cv::Mat> o;
    try {
      const QuietOpenCv quiet;
      impl_->net.setInput(impl_->blob, card_.input_name);
      impl_->net.forward(o, impl_->out_names);
    } catch (const cv::Exception& e) {
      throw ModelError("model '" + card_.model_path.string() + "' failed on " + frame + ": " + cv_reason(e));
    }
    for (std::size_t i = 0; i < o.size(); ++i)
      if (o[i].dims != 4 || o[i].size[2] != hm || o[i].size[3] != wm)
        throw ModelError("model '" + card_.model_path.string() + "': output '" + impl_->out_names[i] + "' has shape " +
                         shape_str(o[i]) + " for a " + std::to_string(wm) + "x" + std::to_string(hm) + " input");
    return o;
  };
  std::vector<cv::Mat> outs = forward("a frame");

  const auto zmax = static_cast<float>(card_.z_max);
  const cv::Rect data_area(ox, oy, w, h);
  if (opt.flip_average) {
    // OpenCV may reuse its output buffers on the next forward pass: keep our own copies.
    for (cv::Mat& o : outs) o = o.clone();
    // Mirror every row's data in place; the padding columns repeat the new edge values, and the
    // padding rows are copies of data rows, so they are mirrored by the same loop.
    for (std::size_t c = 0; c < card_.channels.size(); ++c)
      for (int y = 0; y < hm; ++y) {
        float* row = blob + c * plane + static_cast<std::size_t>(y) * wm;
        std::reverse(row + ox, row + ox + w);
        std::fill(row, row + ox, row[ox]);
        std::fill(row + ox + w, row + wm, row[ox + w - 1]);
      }
    std::vector<cv::Mat> mirrored = forward("a mirrored frame");
    for (std::size_t i = 0; i < outs.size(); ++i) {
      cv::Mat mine = cv::Mat(hm, wm, CV_32F, outs[i].ptr<float>())(data_area);
      cv::Mat back;
      cv::flip(cv::Mat(hm, wm, CV_32F, mirrored[i].ptr<float>())(data_area), back, 1);
      cv::addWeighted(mine, 0.5, back, 0.5, 0.0, mine);
    }
  }
  const cv::Mat d = cv::Mat(hm, wm, CV_32F, outs[0].ptr<float>())(data_area);
  cv::Mat depth(h, w, CV_32F);
  if (f > 1) {
    depth = d * zmax;  // the residual (or depth) in metres, at 1/f; composed at full size below
  } else if (card_.depth_mode == DepthOutputMode::Residual) {
    cv::Mat pr = as_mat(prior);
    depth = pr + d * zmax;
  } else {
    depth = d * zmax;
  }
  // NaN/inf depth is no measurement: it becomes invalid (0) below and is counted, never filled
  // with a made-up value; a frame without any finite depth means the model is broken.
  NetworkOutput r;
  r.model_pixels = depth.total();
  r.non_finite = count_non_finite(depth);
  if (r.non_finite == r.model_pixels)
    throw ModelError("model '" + card_.model_path.string() + "' output NaN or infinite depth at every pixel of a " +
                     std::to_string(w) + "x" + std::to_string(h) + " input; expected finite depth");
  r.depth = Image<float>(sparse.width(), sparse.height());
  cv::Mat full = as_mat(r.depth);
  // Bilinear resizing carries NaN to the pixels interpolated from it, so holes stay holes.
  if (depth_fits && f == 1) depth.copyTo(full);
  else cv::resize(depth, full, full.size(), 0, 0, cv::INTER_LINEAR);
  if (f > 1 && card_.depth_mode == DepthOutputMode::Residual) full += as_mat(nearest_fill(sparse).depth);
  if (card_.has_laplace_scale) {
    const cv::Mat s = cv::Mat(hm, wm, CV_32F, outs[1].ptr<float>())(data_area);
    r.scale = Image<float>(sparse.width(), sparse.height());
    cv::Mat sf = as_mat(*r.scale);
    if (depth_fits && f == 1) s.copyTo(sf);
    else cv::resize(s, sf, sf.size(), 0, 0, cv::INTER_LINEAR);
    const auto lo = static_cast<float>(card_.min_scale);
    for (float& v : r.scale->storage()) v = std::isfinite(v) ? std::max(v, lo) : lo;
    if (opt.calibrate && card_.calibration) card_.calibration->apply(*r.scale);
  }
  const float* in = sparse.data();
  float* out = r.depth.data();
  const auto k = static_cast<float>(opt.lower_bound_scales);
  const float* b = k > 0.0f && r.scale ? r.scale->data() : nullptr;
  float* measured_b = opt.measured_min_scale && r.scale ? r.scale->data() : nullptr;
  const auto min_b = static_cast<float>(card_.min_scale);
  for (std::size_t i = 0; i < r.depth.size(); ++i) {
    if (keep_measured && in[i] > 0.0f && std::isfinite(in[i])) {
      out[i] = in[i];
      if (measured_b) measured_b[i] = min_b;
      continue;
    }
    if (!std::isfinite(out[i])) out[i] = 0.0f;        // the network gave no depth here
    else if (!(out[i] > 1e-3f)) out[i] = 1e-3f;       // dense elsewhere: never 0
    if (b && out[i] > 0.0f) {
      const float lower = out[i] - k * b[i];
      out[i] = lower >= 0.5f * out[i] ? lower : 0.0f;
    }
  }
  if (opt.near_surface_px > 0) {
    // Invalid (0) pixels must not win the minimum: they become +inf for the erosion.
    cv::Mat z = as_mat(r.depth).clone();
    z.setTo(std::numeric_limits<float>::infinity(), z <= 0.0f);
    const int side = 2 * opt.near_surface_px + 1;
    cv::Mat nearest;
    cv::erode(z, nearest, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(side, side)), cv::Point(-1, -1), 1,
              cv::BORDER_REPLICATE);
    const float* zn = nearest.ptr<float>();
    for (std::size_t i = 0; i < r.depth.size(); ++i) {
      if (keep_measured && in[i] > 0.0f && std::isfinite(in[i])) continue;
      if (out[i] > 0.0f && zn[i] < out[i]) out[i] = zn[i];
    }
  }
  return r;
}

}  // namespace augplan::complete
