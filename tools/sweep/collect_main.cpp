// augplan-collect (run as `augplan collect DIR`): the long CSV, the Markdown summary and PNG
// plots of a sweep folder. A separate program so that the augplan CLI does not load OpenCV.
#include <CLI/CLI.hpp>
#include <iostream>

#include "augplan/runtime/runner.hpp"
#include "collect.hpp"
#include "layouts.hpp"
#include "plots.hpp"
#include "trajectory_plot.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace augplan::sweep;
  CLI::App app{"augplan collect — tables and plots of a sweep folder (works on partial results)"};
  fs::path dir, out;
  std::vector<std::string> bars, dists, metrics;
  bool summary_only = false;
  app.add_option("dir", dir, "sweep folder (augplan sweep --out)")->required()->check(CLI::ExistingDirectory);
  app.add_option("--out", out, "output folder (default: DIR/collect)");
  app.add_option("--bar", bars, "bar chart of this metric's mean per group (repeatable), e.g. --bar success");
  app.add_option("--dist", dists, "box plot of this metric per group (repeatable), e.g. --dist path_length");
  app.add_option("--metrics", metrics, "metrics in the Markdown table (default: all)")->delimiter(',');
  app.add_flag("--summary-only", summary_only, "use only end-of-run summary records");
  // Paper layouts (tools/sweep/layouts.hpp) and the Fig. 1-style trajectory plot.
  std::vector<std::string> layouts;
  LayoutOptions lo;
  TrajectoryPlotOptions to;
  bool trajectories = false;
  fs::path map_file;
  double slice_height = 0;
  app.add_option("--layout", layouts, "paper table: online (Table II top), global (Table II bottom), map_quality "
                                      "(Table III) -> table_<layout>.md (repeatable)")
      ->check(CLI::IsMember(layout_names()));
  app.add_option("--row-key", lo.row_keys, "layout rows: swept key(s), comma-separated (default: vars.sensor; "
                                          "global: vars.sensor,vars.planner)")->delimiter(',');
  app.add_option("--col-key", lo.col_key, "global layout: columns (default vars.radius)");
  app.add_option("--table-key", lo.table_key, "global layout: one table per value (default vars.pair)");
  app.add_option("--stage", lo.stage, "layouts: the stage whose records to use (default: the only eval.planning / "
                                     "eval.map stage)");
  app.add_flag("--trajectories", trajectories, "draw every cell's trajectory CSV (goal_id,t,x,y,z) -> trajectories.png");
  app.add_option("--map", map_file, "--trajectories over the ESDF slice of this .augmap")->check(CLI::ExistingFile);
  auto* zh = app.add_option("--slice-height", slice_height, "slice height z in m (default: median z of the trajectories)");
  app.add_option("--group-key", to.group_key, "--trajectories: colour per value of this key (default vars.sensor)");
  CLI11_PARSE(app, argc, argv);
  if (!map_file.empty()) to.map_file = map_file;
  if (zh->count()) to.slice_height = slice_height;
  if (out.empty()) out = dir / "collect";
  Collected c;
  try {
    c = collect(dir, summary_only);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  int missing = 0, failed = 0;
  for (const auto& [i, s] : c.cell_status) {
    missing += s == "missing";
    failed += s == "failed";
  }
  for (const auto& m : metrics)
    if (std::find(c.metric_names.begin(), c.metric_names.end(), m) == c.metric_names.end())
      std::cerr << "warning: --metrics " << m << ": no record has this metric\n";
  int code = 0;
  try {
    augplan::write_file_atomically(out / "results.csv", to_csv(c));
    augplan::write_file_atomically(out / "summary.md", to_markdown(c, metrics));
    std::cout << "wrote " << (out / "results.csv").string() << " (" << c.rows.size() << " rows) and "
              << (out / "summary.md").string() << "\n";
    for (const auto& m : bars) {
      const fs::path png = out / ("bar_" + m + ".png");
      if (plot_bars(c, m, png))
        std::cout << "wrote " << png.string() << "\n";
      else {
        std::cerr << "error: --bar " << m << ": no record has this metric\n";
        code = 2;
      }
    }
    for (const auto& m : dists) {
      const fs::path png = out / ("dist_" + m + ".png");
      if (plot_distribution(c, m, png))
        std::cout << "wrote " << png.string() << "\n";
      else {
        std::cerr << "error: --dist " << m << ": no record has this metric\n";
        code = 2;
      }
    }
    for (const auto& l : layouts) {
      const fs::path md = out / ("table_" + l + ".md");
      augplan::write_file_atomically(md, layout_table(c, l, lo));
      std::cout << "wrote " << md.string() << "\n";
    }
    if (trajectories) {
      const fs::path png = out / "trajectories.png";
      const TrajectoryPlot p = plot_trajectories(c, to, png);
      int n = 0;
      for (int k : p.counts) n += k;
      std::cout << "wrote " << png.string() << " (" << n << " trajectories, " << p.groups.size() << " groups)\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  std::cout << c.cells.size() << " cells: " << c.cells.size() - static_cast<std::size_t>(missing + failed)
            << " done, " << failed << " failed, " << missing << " missing (listed in summary.md)\n";
  for (const auto& p : c.problems) std::cerr << "warning: " << p << "\n";
  return code;
}
