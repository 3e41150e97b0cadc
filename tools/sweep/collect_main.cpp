// augplan-collect (run as `augplan collect DIR`): the long CSV, the Markdown summary and PNG
// plots of a sweep folder. A separate program so that the augplan CLI does not load OpenCV.
#include <CLI/CLI.hpp>
#include <iostream>

#include "augplan/runtime/runner.hpp"
#include "collect.hpp"
#include "plots.hpp"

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
  CLI11_PARSE(app, argc, argv);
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
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  std::cout << c.cells.size() << " cells: " << c.cells.size() - static_cast<std::size_t>(missing + failed)
            << " done, " << failed << " failed, " << missing << " missing (listed in summary.md)\n";
  for (const auto& p : c.problems) std::cerr << "warning: " << p << "\n";
  return code;
}
