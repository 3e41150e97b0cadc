// augplan_world_plan — writes a top-down plan PNG of a world: an occupancy slice at a height,
// optionally with waypoints (a polyline; start green, end blue).
//
//   augplan_world_plan --layout four_rooms --height 1.0 -o plan.png
//   augplan_world_plan --layout my.yaml --seed 3 --waypoints "-4,-4,1 0,-2.5,1 4,4,1" -o p.png
//   augplan_world_plan --layout four_rooms --waypoints-file path.txt -o p.png   (x y z per line)
//   augplan_world_plan --generator office --seed 17 --emit-layout office_17.yaml -o p.png
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "augplan/sim/layout.hpp"
#include "augplan/sim/plan_image.hpp"
#include "augplan/sim/sim_world.hpp"
#include "augplan/sim/world_generator.hpp"

namespace {

std::vector<Eigen::Vector3d> parse_points(const std::string& text, const std::string& what) {
  std::vector<Eigen::Vector3d> out;
  std::string t = text;
  for (char& c : t)
    if (c == ',' || c == ';' || c == '\n' || c == '\t') c = ' ';
  std::istringstream ss(t);
  std::vector<double> v;
  double x;
  while (ss >> x) v.push_back(x);
  if (!ss.eof()) throw std::runtime_error(what + ": expected numbers (x y z per waypoint)");
  if (v.size() % 3 != 0) throw std::runtime_error(what + ": expected x y z triples, got " + std::to_string(v.size()) + " numbers");
  for (std::size_t i = 0; i < v.size(); i += 3) out.emplace_back(v[i], v[i + 1], v[i + 2]);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Top-down plan PNG of an augplan world (occupancy slice at a height, optional waypoints)"};
  std::string layout = "four_rooms", output = "plan.png", waypoints, waypoints_file, generator, emit_layout;
  int seed = 0;
  augplan::sim::PlanOptions opt;
  app.add_option("--layout", layout, "built-in layout (four_rooms, industrial_hall, office_corridor) or a layout/mesh file");
  app.add_option("--seed", seed, "world seed (0 = canonical); with --generator the generated world's seed")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--generator", generator, "a generated world of this family (apartment, office, house, hall) instead of --layout");
  app.add_option("--emit-layout", emit_layout, "with --generator: also write the generated layout YAML here");
  app.add_option("--height", opt.height, "slice height, m (world z)");
  app.add_option("--band", opt.band, "if > 0: occupied anywhere within height +- band/2, m");
  app.add_option("--resolution", opt.resolution, "m per pixel")->check(CLI::PositiveNumber);
  app.add_option("--grid", opt.grid_spacing, "grid line spacing, m (0 = none)");
  app.add_option("--waypoints", waypoints, "waypoints \"x,y,z x,y,z ...\"");
  app.add_option("--waypoints-file", waypoints_file, "text file, one waypoint 'x y z' per line");
  app.add_option("-o,--output", output, "PNG to write");
  CLI11_PARSE(app, argc, argv);
  try {
    namespace sim = augplan::sim;
    sim::Scene scene;
    if (!generator.empty()) {
      sim::GeneratorOptions go;
      go.family = sim::world_family_from(generator);
      go.seed = static_cast<std::uint64_t>(seed);
      const sim::GeneratedWorld g = sim::generate_world(go);
      if (!emit_layout.empty()) {
        std::ofstream out(emit_layout);
        out << g.layout;
        if (!out) throw std::runtime_error(emit_layout + ": cannot write");
      }
      std::printf("%s: %.1f x %.1f x %.2f m, %zu rooms, %zu openings\n", g.name.c_str(), g.footprint.sizes().x(),
                  g.footprint.sizes().y(), g.height, g.rooms.size(), g.openings.size());
      scene = sim::generated_scene(go);
    } else {
      if (!emit_layout.empty()) throw std::runtime_error("--emit-layout needs --generator");
      scene = sim::load_world_scene(layout, static_cast<std::uint64_t>(seed));
    }
    const sim::SimWorld world(std::move(scene));
    if (!waypoints.empty()) opt.waypoints = parse_points(waypoints, "--waypoints");
    if (!waypoints_file.empty()) {
      std::ifstream in(waypoints_file);
      if (!in) throw std::runtime_error(waypoints_file + ": cannot open");
      std::stringstream ss;
      ss << in.rdbuf();
      for (const auto& p : parse_points(ss.str(), waypoints_file)) opt.waypoints.push_back(p);
    }
    const auto img = augplan::sim::render_plan(world, opt);
    augplan::sim::write_plan_png(output, img);
    std::printf("wrote %s (%dx%d px, %.3f m/px, slice z = %.2f m)\n", output.c_str(), img.width(), img.height(),
                opt.resolution, opt.height);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
