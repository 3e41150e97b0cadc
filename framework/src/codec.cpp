#include "augplan/codec.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "augplan/input_checks.hpp"
#include "augplan/messages.hpp"

namespace augplan {
namespace {

class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}
  template <typename T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    out_.append(s);
  }
  template <typename T>
  void image(const Image<T>& im) {
    pod<std::int32_t>(im.width());
    pod<std::int32_t>(im.height());
    pod<std::int32_t>(im.channels());
    out_.append(reinterpret_cast<const char*>(im.data()), im.size() * sizeof(T));
  }
  void iso(const Eigen::Isometry3d& T) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) pod<double>(T.matrix()(r, c));
  }
  void vec3(const Eigen::Vector3d& v) {
    pod(v.x());
    pod(v.y());
    pod(v.z());
  }

 private:
  std::string& out_;
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <typename T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  /// A double that must be finite (NaN or inf in a recorded stamp or coordinate is corruption).
  double real(const char* field) { return check_finite(pod<double>(), at(field)); }
  /// An image of `channels` channels (the type fixes it: depth 1, RGB 3, labels 1). The size is
  /// checked against the bytes left before anything is allocated.
  template <typename T>
  Image<T> image(const char* field, int channels) {
    const auto w = pod<std::int32_t>(), h = pod<std::int32_t>(), c = pod<std::int32_t>();
    if (w < 0 || h < 0 || w > kMaxImageSide || h > kMaxImageSide)
      input_error(at(field), "corrupt image header: expected a size in [0, " + std::to_string(kMaxImageSide) +
                                 "] px, got " + std::to_string(w) + " x " + std::to_string(h));
    if (c != channels)
      input_error(at(field), "expected " + std::to_string(channels) + (channels == 1 ? " channel" : " channels") +
                                 ", got " + std::to_string(c));
    const std::uint64_t pixels = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
    constexpr std::uint64_t kMaxPixels = std::uint64_t{kMaxImageSide} * kMaxImageSide;
    check_count(static_cast<long double>(pixels), kMaxPixels, at(field), sizeof(T) * static_cast<std::uint64_t>(c),
                in_.size() - pos_);
    Image<T> im(w, h, c);
    std::memcpy(im.data(), in_.data() + pos_, im.size() * sizeof(T));
    pos_ += im.size() * sizeof(T);
    return im;
  }
  Eigen::Isometry3d iso(const char* field) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) {
        const double v = pod<double>();
        if (!std::isfinite(v))
          input_error(at(field), "expected a transform of finite numbers, got " + num(v) + " in row " +
                                     std::to_string(r) + ", column " + std::to_string(c));
        T.matrix()(r, c) = v;
      }
    return T;
  }
  Eigen::Vector3d vec3(const char* field) {
    const double x = pod<double>(), y = pod<double>(), z = pod<double>();
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      input_error(at(field), "expected finite coordinates, got (" + num(x) + ", " + num(y) + ", " + num(z) + ")");
    return {x, y, z};
  }
  std::uint64_t count(std::size_t element_size) {
    const auto n = pod<std::uint64_t>();
    if (element_size && n > (in_.size() - pos_) / element_size)
      throw std::runtime_error("corrupt array length in recording");
    return n;
  }
  void done() const {
    if (pos_ != in_.size()) throw std::runtime_error("trailing bytes after message in recording");
  }

 private:
  void need(std::size_t n) const {
    if (in_.size() - pos_ < n) throw std::runtime_error("truncated message in recording");
  }
  // No file here: the caller (replay) prefixes the file, record and tick.
  static InputSource at(const char* field) { return InputSource{"", 0, field}; }
  std::string_view in_;
  std::size_t pos_ = 0;
};

PlanStatus plan_status_from(std::uint8_t v) {
  if (v > static_cast<std::uint8_t>(PlanStatus::Unknown)) throw std::runtime_error("corrupt plan status in recording");
  return static_cast<PlanStatus>(v);
}

}  // namespace

bool is_recordable(std::string_view t) {
  return t == RgbImage::kTypeName || t == DepthImage::kTypeName || t == LabelImage::kTypeName ||
         t == CameraInfo::kTypeName || t == Pose::kTypeName || t == VehicleState::kTypeName ||
         t == PointCloud::kTypeName || t == Trajectory::kTypeName || t == Goal::kTypeName ||
         t == Metrics::kTypeName || t == Path::kTypeName;
}

void encode_message(const Message& msg, std::string& out) {
  Writer w(out);
  w.pod(msg.stamp);
  const std::string_view t = msg.type_name();
  if (t == RgbImage::kTypeName) {
    const auto& m = static_cast<const RgbImage&>(msg);
    w.image(m.image);
    w.str(m.frame_id);
  } else if (t == DepthImage::kTypeName) {
    const auto& m = static_cast<const DepthImage&>(msg);
    w.image(m.depth);
    w.pod<std::uint8_t>(m.confidence ? 1 : 0);
    if (m.confidence) w.image(*m.confidence);
    w.str(m.confidence_kind);
    w.str(m.frame_id);
  } else if (t == LabelImage::kTypeName) {
    const auto& m = static_cast<const LabelImage&>(msg);
    w.image(m.labels);
    w.str(m.meaning);
    w.str(m.frame_id);
  } else if (t == CameraInfo::kTypeName) {
    const auto& m = static_cast<const CameraInfo&>(msg);
    w.pod<std::int32_t>(m.width);
    w.pod<std::int32_t>(m.height);
    w.pod(m.fx);
    w.pod(m.fy);
    w.pod(m.cx);
    w.pod(m.cy);
    w.str(m.frame_id);
  } else if (t == Pose::kTypeName) {
    const auto& m = static_cast<const Pose&>(msg);
    w.iso(m.T_parent_child);
    w.str(m.frame_id);
    w.str(m.child_frame_id);
  } else if (t == VehicleState::kTypeName) {
    const auto& m = static_cast<const VehicleState&>(msg);
    w.vec3(m.position);
    w.vec3(m.velocity);
    w.vec3(m.acceleration);
    w.pod(m.yaw);
  } else if (t == PointCloud::kTypeName) {
    const auto& m = static_cast<const PointCloud&>(msg);
    w.pod<std::uint64_t>(m.points.size());
    for (const auto& p : m.points) {
      w.pod(p.x());
      w.pod(p.y());
      w.pod(p.z());
    }
    w.pod<std::uint64_t>(m.colors.size());
    for (const auto& c : m.colors) w.pod(c);
    w.pod<std::uint64_t>(m.intensities.size());
    for (float i : m.intensities) w.pod(i);
    w.iso(m.T_world_sensor);
    w.str(m.frame_id);
  } else if (t == Trajectory::kTypeName) {
    const auto& m = static_cast<const Trajectory&>(msg);
    w.pod(m.t_start);
    w.pod<std::uint64_t>(m.segments.size());
    for (const auto& s : m.segments) {
      w.pod(s.duration);
      w.pod<std::int32_t>(static_cast<std::int32_t>(s.coefficients.rows()));
      w.pod<std::int32_t>(static_cast<std::int32_t>(s.coefficients.cols()));
      for (Eigen::Index c = 0; c < s.coefficients.cols(); ++c)
        for (Eigen::Index r = 0; r < s.coefficients.rows(); ++r) w.pod(s.coefficients(r, c));
    }
    w.pod(static_cast<std::uint8_t>(m.status));
    w.str(m.detail);
    w.pod<std::int32_t>(m.goal_id);
  } else if (t == Path::kTypeName) {
    const auto& m = static_cast<const Path&>(msg);
    w.pod<std::uint64_t>(m.waypoints.size());
    for (const auto& p : m.waypoints) w.vec3(p);
    w.pod(static_cast<std::uint8_t>(m.status));
    w.str(m.detail);
    w.pod<std::int32_t>(m.goal_id);
  } else if (t == Goal::kTypeName) {
    const auto& m = static_cast<const Goal&>(msg);
    w.vec3(m.position);
    w.pod<std::uint8_t>(m.yaw ? 1 : 0);
    w.pod(m.yaw.value_or(0.0));
    w.pod(m.tolerance);
    w.pod<std::int32_t>(m.id);
  } else if (t == Metrics::kTypeName) {
    const auto& m = static_cast<const Metrics&>(msg);
    w.pod<std::uint64_t>(m.values.size());
    for (const auto& [k, v] : m.values) {
      w.str(k);
      w.pod(v);
    }
    w.pod<std::uint64_t>(m.labels.size());
    for (const auto& [k, v] : m.labels) {
      w.str(k);
      w.str(v);
    }
  } else {
    throw std::invalid_argument("messages of type " + std::string(t) + " cannot be recorded");
  }
}

std::shared_ptr<const Message> decode_message(std::string_view t, std::string_view bytes) {
  Reader r(bytes);
  const double stamp = r.real("stamp");
  std::shared_ptr<Message> out;
  if (t == RgbImage::kTypeName) {
    auto m = std::make_shared<RgbImage>();
    m->image = r.image<std::uint8_t>("image", 3);
    m->frame_id = r.str();
    out = m;
  } else if (t == DepthImage::kTypeName) {
    auto m = std::make_shared<DepthImage>();
    m->depth = r.image<float>("depth image", 1);
    if (r.pod<std::uint8_t>()) m->confidence = r.image<float>("confidence image", 1);
    m->confidence_kind = r.str();
    m->frame_id = r.str();
    out = m;
  } else if (t == LabelImage::kTypeName) {
    auto m = std::make_shared<LabelImage>();
    m->labels = r.image<std::uint16_t>("label image", 1);
    m->meaning = r.str();
    m->frame_id = r.str();
    out = m;
  } else if (t == CameraInfo::kTypeName) {
    auto m = std::make_shared<CameraInfo>();
    m->width = r.pod<std::int32_t>();
    m->height = r.pod<std::int32_t>();
    m->fx = r.real("fx");
    m->fy = r.real("fy");
    m->cx = r.real("cx");
    m->cy = r.real("cy");
    m->frame_id = r.str();
    out = m;
  } else if (t == Pose::kTypeName) {
    auto m = std::make_shared<Pose>();
    m->T_parent_child = r.iso("T_parent_child");
    m->frame_id = r.str();
    m->child_frame_id = r.str();
    out = m;
  } else if (t == VehicleState::kTypeName) {
    auto m = std::make_shared<VehicleState>();
    m->position = r.vec3("position");
    m->velocity = r.vec3("velocity");
    m->acceleration = r.vec3("acceleration");
    m->yaw = r.real("yaw");
    out = m;
  } else if (t == PointCloud::kTypeName) {
    auto m = std::make_shared<PointCloud>();
    m->points.resize(r.count(12));
    for (auto& p : m->points) {
      const float x = r.pod<float>(), y = r.pod<float>(), z = r.pod<float>();
      p = {x, y, z};
    }
    m->colors.resize(r.count(3));
    for (auto& c : m->colors) c = r.pod<std::array<std::uint8_t, 3>>();
    m->intensities.resize(r.count(4));
    for (auto& i : m->intensities) i = r.pod<float>();
    m->T_world_sensor = r.iso("T_world_sensor");
    m->frame_id = r.str();
    out = m;
  } else if (t == Trajectory::kTypeName) {
    auto m = std::make_shared<Trajectory>();
    m->t_start = r.real("t_start");
    m->segments.resize(r.count(16));
    for (auto& s : m->segments) {
      s.duration = r.real("segment duration");
      const auto rows = r.pod<std::int32_t>(), cols = r.pod<std::int32_t>();
      if (rows < 0 || cols < 0 || rows > 16 || cols > 64)
        throw std::runtime_error("corrupt trajectory segment in recording");
      s.coefficients.resize(rows, cols);
      for (int c = 0; c < cols; ++c)
        for (int rr = 0; rr < rows; ++rr) s.coefficients(rr, c) = r.pod<double>();
    }
    m->status = plan_status_from(r.pod<std::uint8_t>());
    m->detail = r.str();
    m->goal_id = r.pod<std::int32_t>();
    out = m;
  } else if (t == Path::kTypeName) {
    auto m = std::make_shared<Path>();
    m->waypoints.resize(r.count(24));
    for (auto& p : m->waypoints) p = r.vec3("waypoint");
    m->status = plan_status_from(r.pod<std::uint8_t>());
    m->detail = r.str();
    m->goal_id = r.pod<std::int32_t>();
    out = m;
  } else if (t == Goal::kTypeName) {
    auto m = std::make_shared<Goal>();
    m->position = r.vec3("position");
    const bool has_yaw = r.pod<std::uint8_t>() != 0;
    const double yaw = r.real("yaw");
    if (has_yaw) m->yaw = yaw;
    m->tolerance = r.real("tolerance");
    m->id = r.pod<std::int32_t>();
    out = m;
  } else if (t == Metrics::kTypeName) {
    auto m = std::make_shared<Metrics>();
    m->values.resize(r.count(16));
    for (auto& [k, v] : m->values) {
      k = r.str();
      v = r.pod<double>();
    }
    m->labels.resize(r.count(16));
    for (auto& [k, v] : m->labels) {
      k = r.str();
      v = r.str();
    }
    out = m;
  } else {
    throw std::runtime_error("unknown message type '" + std::string(t) + "' in recording");
  }
  r.done();
  out->stamp = stamp;
  return out;
}

}  // namespace augplan
