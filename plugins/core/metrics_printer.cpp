// core.metrics_printer — logs metrics records and prints a summary table at the end.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"
#include "core_stages.hpp"

namespace augplan::core {
namespace {

constexpr Input<Metrics> kIn{"in"};

struct MetricsPrinterParams {
  std::int64_t every = 1;
  std::vector<std::string> keys;
};

const ParamSet<MetricsPrinterParams>& metrics_printer_params() {
  using P = MetricsPrinterParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("every", &P::every).at_least(0).describe("log every n-th record (0: only the final table)")
      .bind("keys", &P::keys).describe("values to show (empty: all)");
  return set;
}

class MetricsPrinter final : public Stage {
 public:
  explicit MetricsPrinter(StageContext& ctx)
      : ctx_(ctx), params_(metrics_printer_params().read(ctx.params())) {}

  void process(Io& io) override {
    auto m = kIn(io);
    ++count_;
    for (const auto& [k, v] : m->values) {
      if (!wanted(k)) continue;
      auto& s = stats_[k];
      if (s.n == 0) order_.push_back(k);
      ++s.n;
      if (std::isfinite(v)) {
        ++s.finite;
        s.sum += v;
        s.min = s.finite == 1 ? v : std::min(s.min, v);
        s.max = s.finite == 1 ? v : std::max(s.max, v);
      }
    }
    if (params_.every > 0 && (count_ - 1) % params_.every == 0) {
      std::ostringstream line;
      line << "t=" << io.time() << "s";
      for (const auto& [k, v] : m->values)
        if (wanted(k)) line << " " << k << "=" << v;
      for (const auto& [k, v] : m->labels) line << " " << k << "=" << v;
      ctx_.log().info("{}", line.str());
    }
  }

  void finish() override {
    if (order_.empty()) return;
    std::size_t w = 6;
    for (const auto& k : order_) w = std::max(w, k.size());
    std::ostringstream s;
    s << "metrics from '" << ctx_.name() << "' (" << count_ << " records)\n"
      << std::left << std::setw(static_cast<int>(w)) << "metric" << std::right << std::setw(8)
      << "n" << std::setw(14) << "mean" << std::setw(14) << "min" << std::setw(14) << "max" << "\n";
    for (const auto& k : order_) {
      const auto& st = stats_[k];
      s << std::left << std::setw(static_cast<int>(w)) << k << std::right << std::setw(8) << st.n;
      if (st.finite)
        s << std::setw(14) << st.sum / static_cast<double>(st.finite) << std::setw(14) << st.min
          << std::setw(14) << st.max;
      else
        s << std::setw(14) << "-" << std::setw(14) << "-" << std::setw(14) << "-";
      s << "\n";
    }
    std::cout << s.str() << std::flush;
  }

 private:
  struct Stat {
    std::int64_t n = 0, finite = 0;
    double sum = 0, min = 0, max = 0;
  };
  bool wanted(const std::string& k) const {
    const auto& keys = params_.keys;
    return keys.empty() || std::find(keys.begin(), keys.end(), k) != keys.end();
  }
  StageContext& ctx_;
  MetricsPrinterParams params_;
  std::int64_t count_ = 0;
  std::map<std::string, Stat> stats_;
  std::vector<std::string> order_;
};

}  // namespace

StageSpec metrics_printer_spec() {
  StageSpec s = StageSpec::of<MetricsPrinter>(
      "core.metrics_printer",
      "Logs metrics records as they arrive and prints a table (count, mean, min, max per "
      "value) when the run ends.");
  s.inputs = {kIn.declare("metrics records")};
  return add_params(s, metrics_printer_params());
}

}  // namespace augplan::core
