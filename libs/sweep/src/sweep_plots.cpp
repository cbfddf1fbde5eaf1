#include "nmg/sweep/sweep_plots.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <numeric>
#include <sstream>

#include "nmg/sweep/field_catalog.h"

namespace nmg::sweep {

double PlotPoint::mean() const { return std::accumulate(ys.begin(), ys.end(), 0.0) / static_cast<double>(ys.size()); }
double PlotPoint::min() const { return *std::min_element(ys.begin(), ys.end()); }
double PlotPoint::max() const { return *std::max_element(ys.begin(), ys.end()); }

std::string file_name_part(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return out;
}

namespace {

std::optional<double> plotted_value(const std::string& text) {
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  return number_of(text);
}

// The values of field k in the plan's order of first appearance.
std::vector<std::string> values_in_order(const SweepPlan& plan, std::size_t k) {
  std::vector<std::string> out;
  for (const auto& r : plan.runs)
    if (std::find(out.begin(), out.end(), r.values[k].second) == out.end()) out.push_back(r.values[k].second);
  return out;
}

std::string series_label(const SweepRun& run, std::size_t k) {
  std::string label;
  for (std::size_t j = 0; j < run.values.size(); ++j) {
    if (j == k) continue;
    label += (label.empty() ? "" : ", ") + run.values[j].first + " = " + run.values[j].second;
  }
  return label;
}

SweepPlot plot_of(const SweepPlan& plan, const std::vector<MetricValues>& metrics, const std::vector<bool>& ok,
                  const std::string& metric, std::size_t k) {
  SweepPlot plot;
  plot.metric = metric;
  plot.field = plan.fields[k];
  plot.png_file = file_name_part(metric) + "__vs__" + file_name_part(plan.fields[k]) + ".png";
  const std::vector<std::string> xs = values_in_order(plan, k);
  const bool numeric = std::all_of(xs.begin(), xs.end(), [](const auto& v) { return number_of(v).has_value(); });
  if (!numeric) plot.x_labels = xs;
  std::map<std::string, std::size_t> series_index;
  std::map<std::pair<std::size_t, std::string>, std::size_t> point_index;  // (series, x text) -> point
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (!ok[i]) continue;
    const auto it = metrics[i].find(metric);
    if (it == metrics[i].end()) continue;
    const auto y = plotted_value(it->second);
    if (!y) continue;
    const SweepRun& run = plan.runs[i];
    const std::string label = series_label(run, k);
    const auto [s, new_series] = series_index.emplace(label, plot.series.size());
    if (new_series) plot.series.push_back({label, {}});
    const std::string& x_text = run.values[k].second;
    const auto [p, new_point] = point_index.emplace(std::make_pair(s->second, x_text), plot.series[s->second].points.size());
    if (new_point) {
      const double x = numeric ? *number_of(x_text)
                               : static_cast<double>(std::find(xs.begin(), xs.end(), x_text) - xs.begin());
      plot.series[s->second].points.push_back({x, {}});
    }
    plot.series[s->second].points[p->second].ys.push_back(*y);
  }
  for (auto& s : plot.series)
    std::sort(s.points.begin(), s.points.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  return plot;
}

// A gnuplot single-quoted string: only ' needs escaping (as '').
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c == '\n' ? ' ' : c);
  return q + "'";
}

std::string number(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

}  // namespace

std::vector<SweepPlot> sweep_plots(const SweepPlan& plan, const std::vector<RunResult>& results) {
  std::vector<MetricValues> metrics;
  std::vector<bool> ok;
  for (const auto& r : results) {
    metrics.push_back(r.summary ? metric_values(*r.summary) : MetricValues{});
    ok.push_back(r.verdict && r.verdict->status == RunStatus::Ok);
  }
  std::vector<SweepPlot> plots;
  for (const std::string& metric : metric_columns(results)) {
    for (std::size_t k = 0; k < plan.fields.size(); ++k) {
      SweepPlot p = plot_of(plan, metrics, ok, metric, k);
      if (!p.series.empty()) plots.push_back(std::move(p));
    }
  }
  return plots;
}

std::string plots_script(const std::vector<SweepPlot>& plots, const std::string& title) {
  std::ostringstream out;
  out << "# The plots of sweep " << title << ": written by nmg sweep (libs/sweep); edit it and re-run it\n"
         "# in this folder: gnuplot plots.gp\n"
         "set terminal pngcairo size 900,600 noenhanced font 'sans,11'\n"
         "set encoding utf8\n"
         "set grid\n"
         "set key outside bottom center horizontal\n"
         "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n";
  std::size_t block = 0;
  for (const SweepPlot& p : plots) {
    out << "\nset output " << quoted(p.png_file) << "\n"
        << "set title " << quoted(title + ": " + p.metric + " (mean, min to max over seeds; dots: each seed)") << "\n"
        << "set xlabel " << quoted(p.field) << "\n"
        << "set ylabel " << quoted(p.metric) << "\n";
    if (p.x_labels.empty()) {
      out << "set xtics autofreq\n";
    } else {
      out << "set xtics (";
      for (std::size_t i = 0; i < p.x_labels.size(); ++i) out << (i ? ", " : "") << quoted(p.x_labels[i]) << " " << i;
      out << ")\n";
    }
    std::string plot_line;
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      const PlotSeries& series = p.series[s];
      const std::string mean_block = "$mean" + std::to_string(block), seed_block = "$seeds" + std::to_string(block);
      ++block;
      out << mean_block << " << EOD\n";
      for (const auto& pt : series.points)
        out << number(pt.x) << " " << number(pt.mean()) << " " << number(pt.min()) << " " << number(pt.max()) << "\n";
      out << "EOD\n" << seed_block << " << EOD\n";
      for (const auto& pt : series.points)
        for (double y : pt.ys) out << number(pt.x) << " " << number(y) << "\n";
      out << "EOD\n";
      const std::string lt = " lt " + std::to_string(s + 1);
      plot_line += std::string(plot_line.empty() ? "plot " : ", \\\n     ") + mean_block +
                   " using 1:2:3:4 with yerrorlines" + lt + " lw 2 title " +
                   quoted(series.label.empty() ? "mean over seeds" : series.label) + ", \\\n     " + seed_block +
                   " using 1:2 with points" + lt + " pt 7 ps 0.6 notitle";
    }
    out << plot_line << "\n";
  }
  out << "set output\n";
  return out.str();
}

}  // namespace nmg::sweep
