// Binary encoding of every recordable message type.
#include <catch2/catch.hpp>

#include "augplan/codec.hpp"
#include "augplan/messages.hpp"
#include "augplan/rng.hpp"

using namespace augplan;

namespace {
template <typename T>
std::shared_ptr<const T> round_trip(const T& m) {
  std::string bytes;
  encode_message(m, bytes);
  auto back = message_cast<T>(decode_message(T::kTypeName, bytes));
  REQUIRE(back);
  CHECK(back->stamp == m.stamp);
  return back;
}
}  // namespace

TEST_CASE("every recordable type survives encode/decode", "[codec]") {
  SECTION("images") {
    DepthImage d;
    d.stamp = 1.25;
    d.depth = Image<float>(4, 3, 1, 2.5f);
    d.depth.at(1, 2) = 0.0f;
    d.confidence = Image<float>(4, 3, 1, 0.1f);
    d.confidence_kind = "laplace_scale";
    auto b = round_trip(d);
    CHECK(b->depth == d.depth);
    CHECK(*b->confidence == *d.confidence);
    CHECK(b->confidence_kind == "laplace_scale");
    RgbImage c;
    c.image = Image<std::uint8_t>(5, 2, 3, 7);
    c.image.at(4, 1, 2) = 200;
    CHECK(round_trip(c)->image == c.image);
    LabelImage l;
    l.labels = Image<std::uint16_t>(2, 2, 1, 3);
    l.meaning = "material";
    CHECK(round_trip(l)->meaning == "material");
  }
  SECTION("geometry") {
    CameraInfo ci;
    ci.width = 320;
    ci.height = 240;
    ci.fx = 262.5;
    ci.cx = 159.5;
    CHECK(round_trip(ci)->fx == 262.5);
    Pose p;
    p.T_parent_child.translate(Eigen::Vector3d(1, 2, 3)).rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
    p.child_frame_id = "camera";
    auto pb = round_trip(p);
    CHECK(pb->T_parent_child.isApprox(p.T_parent_child, 0.0));
    CHECK(pb->child_frame_id == "camera");
    PointCloud pc;
    pc.points = {{1, 2, 3}, {4, 5, 6}};
    pc.intensities = {0.5f, 0.25f};
    auto pcb = round_trip(pc);
    CHECK(pcb->points[1] == Eigen::Vector3f(4, 5, 6));
    CHECK(pcb->intensities[1] == 0.25f);
    VehicleState s;
    s.velocity = {1, 0, -1};
    s.yaw = 0.7;
    CHECK(round_trip(s)->velocity == s.velocity);
    Goal g;
    g.position = {3, 4, 1};
    g.yaw = 1.5;
    g.id = 6;
    auto gb = round_trip(g);
    CHECK(gb->yaw == 1.5);
    CHECK(gb->id == 6);
  }
  SECTION("trajectory and metrics") {
    Trajectory t;
    t.t_start = 3.0;
    PolynomialSegment seg;
    seg.duration = 2.0;
    seg.coefficients = Eigen::MatrixXd::Random(3, 10);
    t.segments = {seg, seg};
    t.status = PlanStatus::InCollision;
    t.detail = "segment 1 hits the wall";
    t.goal_id = 4;
    auto tb = round_trip(t);
    CHECK(tb->segments[1].coefficients == seg.coefficients);
    CHECK(tb->status == PlanStatus::InCollision);
    CHECK(tb->detail == t.detail);
    CHECK(tb->goal_id == 4);
    Path path;
    path.waypoints = {{0, 0, 1}, {3, 4, 1}, {3, 4, 2}};
    path.goal_id = 2;
    path.status = PlanStatus::Success;
    auto pb = round_trip(path);
    CHECK(pb->waypoints == path.waypoints);
    CHECK(pb->length() == Approx(6.0));
    CHECK(pb->status == PlanStatus::Success);
    CHECK(std::string(to_string(PlanStatus::Timeout)) == "timeout");
    CHECK(tb->evaluate(2.5, 1).isApprox(t.evaluate(2.5, 1)));
    Metrics m;
    m.set("rmse", 0.2).set("n", 3).label("sensor", "augmented");
    auto mb = round_trip(m);
    CHECK(mb->value("rmse") == 0.2);
    CHECK(mb->labels[0].second == "augmented");
  }
}

TEST_CASE("truncated and unknown data are errors, not crashes", "[codec]") {
  DepthImage d;
  d.depth = Image<float>(8, 8, 1, 1.0f);
  std::string bytes;
  encode_message(d, bytes);
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, std::size_t{20}, bytes.size() - 1})
    CHECK_THROWS_AS(decode_message("DepthImage", bytes.substr(0, cut)), std::runtime_error);
  CHECK_THROWS_WITH(decode_message("DepthImage", bytes + "x"), "trailing bytes after message in recording");
  CHECK_THROWS_WITH(decode_message("Nope", bytes), "unknown message type 'Nope' in recording");
  MapHandle h;
  std::string out;
  CHECK_THROWS_AS(encode_message(h, out), std::invalid_argument);
  CHECK_FALSE(is_recordable("MapHandle"));
  CHECK(is_recordable("PointCloud"));
}

TEST_CASE("trajectory evaluation: positions and derivatives of a known polynomial", "[messages]") {
  // p(t) = 1 + 2 t + 3 t^2 on x; second segment continues at its own local time.
  Trajectory t;
  PolynomialSegment a;
  a.duration = 1.0;
  a.coefficients = Eigen::MatrixXd::Zero(3, 3);
  a.coefficients.row(0) << 1, 2, 3;
  PolynomialSegment b = a;
  b.coefficients.row(0) << 6, 8, 0;  // continuous at t = 1: p = 6, v = 8
  t.segments = {a, b};
  CHECK(t.duration() == 2.0);
  CHECK(t.evaluate(0.5).x() == Approx(1 + 1 + 0.75));
  CHECK(t.evaluate(0.5, 1).x() == Approx(2 + 3));
  CHECK(t.evaluate(0.5, 2).x() == Approx(6));
  CHECK(t.evaluate(1.5).x() == Approx(6 + 4));
  CHECK(t.evaluate(10.0).x() == Approx(14));  // clamped to the end
  CHECK(t.evaluate(-1.0).x() == Approx(1));
}

TEST_CASE("Rng: reproducible, uniform and normal moments", "[rng]") {
  Rng a(7), b(7), c(8);
  for (int i = 0; i < 10; ++i) REQUIRE(a.next_u64() == b.next_u64());
  CHECK(a.next_u64() != c.next_u64());
  Rng r(1);
  double s = 0, s2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal(1.0, 2.0);
    s += x;
    s2 += x * x;
  }
  CHECK(s / n == Approx(1.0).margin(0.02));
  CHECK(std::sqrt(s2 / n - (s / n) * (s / n)) == Approx(2.0).margin(0.02));
  std::vector<int> hist(10, 0);
  for (int i = 0; i < 100000; ++i) ++hist[r.below(10)];
  for (int h : hist) CHECK(h == Approx(10000).margin(400));
  CHECK(derive_seed(1, "camera") == derive_seed(1, "camera"));
  CHECK(derive_seed(1, "camera") != derive_seed(1, "camerb"));
  CHECK(derive_seed(1, "camera") != derive_seed(2, "camera"));
}
