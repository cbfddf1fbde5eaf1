#include "nmg/results/fig6_script.h"

#include <algorithm>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "nmg/results/number_text.h"
#include "nmg/results/scenario_ids.h"

namespace nmg::results {

namespace {

struct Panel {
  const char* ylabel;
  double display_factor;  // SI to the panel's unit
};

Panel panel_of(Quantity q) {
  switch (q) {
    case Quantity::ActivePower: return {"P (kW)", 1e-3};
    case Quantity::Frequency: return {"f (Hz)", 1.0};
    case Quantity::ReactivePower: return {"Q (kvar)", 1e-3};
    case Quantity::Voltage: return {"V (V peak)", 1.0};
    case Quantity::Phase: return {"θ (deg)", 180.0 / std::numbers::pi};
  }
  return {"", 1.0};
}

// Closings closer than this share of the time axis get one label.
constexpr double kMarkMergeFraction = 0.01;

// A gnuplot single-quoted string: only ' needs escaping (as '').
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c == '\n' ? ' ' : c);
  return q + "'";
}

std::vector<Fig6Plot::Mark> grouped_closings(const Scenario& s, const TimeById& times,
                                             const std::vector<ClosingRecord>& closings, double span_s) {
  std::vector<Fig6Plot::Mark> marks;
  for (const BreakerConfig& b : s.breakers) {
    const auto it = times.find(b.id);
    if (it == times.end() || !it->second) continue;
    marks.push_back({breaker_label(b), *it->second});
    // Its reclosings: records well after the first closing (a tick apart at least).
    for (const ClosingRecord& c : closings)
      if (c.breaker_id == b.id && c.sim_time_s > *it->second + 0.05) marks.push_back({breaker_label(b), c.sim_time_s});
  }
  std::stable_sort(marks.begin(), marks.end(), [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  std::vector<Fig6Plot::Mark> grouped;
  for (const auto& m : marks) {
    if (!grouped.empty() && m.time_s - grouped.back().time_s < kMarkMergeFraction * span_s) {
      grouped.back().label += ", " + m.label;
    } else {
      grouped.push_back(m);
    }
  }
  return grouped;
}

void write_preamble(std::ostream& out, const Fig6Plot& p) {
  out << "# Fig. 6 of Al-Karsani & Khanbaghi for this run: P, f, Q, V and the phase of each IBR,\n"
         "# breaker closings dashed. Written by nmg (libs/results); edit it and re-run it in the\n"
         "# run folder: gnuplot fig6.gp\n"
         "set terminal pngcairo size 1600,2000 noenhanced font 'sans,15'\n"
         "set encoding utf8\n"
      << "set output " << quoted(p.png_file) << "\n"
      << "set datafile separator comma\n"
         "set datafile columnheaders\n"
      << "set xrange [" << round_trip_number(p.t_begin_s) << ":" << round_trip_number(p.t_end_s) << "]\n"
      << "set grid\n";
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                           "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  for (std::size_t i = 0; i < std::size(colours); ++i)
    out << "set linetype " << i + 1 << " linecolor rgb '" << colours[i] << "' linewidth 2\n";
  out << "set linetype cycle " << std::size(colours) << "\n";
  for (const auto& m : p.closings)
    out << "set arrow from " << round_trip_number(m.time_s) << ", graph 0 to " << round_trip_number(m.time_s)
        << ", graph 1 nohead dashtype 2 linecolor rgb 'gray30'\n";
  for (std::size_t k = 0; k < p.shorts.size(); ++k)
    out << "set object " << k + 1 << " rect from " << round_trip_number(p.shorts[k].from_s) << ", graph 0 to "
        << round_trip_number(p.shorts[k].to_s) << ", graph 1 behind fillcolor rgb '#f08080' fillstyle solid 0.6 noborder\n";
  out << "set multiplot layout " << kQuantities.size() << ",1 title " << quoted(p.title)
      << " font 'sans,22' margins 0.08,0.86,0.05,0.95 spacing 0,0.012\n";
}

// The plot elements of one panel: a line per IBR that records the quantity
// (titled in the first panel, which holds the key).
std::vector<std::string> panel_lines(const Fig6Plot& p, std::size_t panel) {
  const double display = panel_of(kQuantities[panel]).display_factor;
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < p.ibrs.size(); ++i) {
    const auto& ch = p.ibrs[i].channels[panel];
    if (!ch) continue;
    lines.push_back((lines.empty() ? quoted(p.data_file) : std::string("''")) + " using (column('time_s')):(column(" +
                    quoted(ch->column) + ")*" + round_trip_number(ch->factor * display) +
                    ") with lines linetype " + std::to_string(i + 1) +
                    (panel == 0 ? " title " + quoted(p.ibrs[i].label) : std::string(" notitle")));
  }
  return lines;
}

void write_band(std::ostream& out, const Fig6Plot& p, std::vector<std::string>& lines) {
  lines.push_back(round_trip_number(0.95 * p.v_star_v) + " with lines dashtype 2 linecolor rgb 'black' title " +
                  quoted("V* ±5 %"));
  lines.push_back(round_trip_number(1.05 * p.v_star_v) + " with lines dashtype 2 linecolor rgb 'black' notitle");
  out << "set key inside right top opaque\n";
}

// Axis labels, the time axis on the bottom panel only, the key and the
// closing labels on the top one.
void write_panel_axes(std::ostream& out, const Fig6Plot& p, std::size_t panel) {
  const Quantity q = kQuantities[panel];
  const bool first = panel == 0, last = panel + 1 == kQuantities.size();
  out << "\n# " << symbol_of(q) << "\n"
      << "set ylabel " << quoted(panel_of(q).ylabel) << "\n"
      << (last ? "set format x '%g'\nset xlabel 'time (s)'\n" : "set format x ''\nunset xlabel\n")
      << (first ? "set key outside right top\n" : "unset key\n");
  if (!first) return;
  for (std::size_t m = 0; m < p.closings.size(); ++m)
    out << "set label " << m + 1 << " " << quoted(p.closings[m].label) << " at "
        << round_trip_number(p.closings[m].time_s) << ", graph 0.97 right rotate by 90 front\n";
  for (std::size_t k = 0; k < p.shorts.size(); ++k)
    out << "set label " << p.closings.size() + k + 1 << " " << quoted(p.shorts[k].label) << " at "
        << round_trip_number(p.shorts[k].to_s) << ", graph 0.03 left rotate by 90 front textcolor rgb '#b22222'\n";
}

void write_empty_panel(std::ostream& out, Quantity q) {
  out << "set label 100 " << quoted(std::string(symbol_of(q)) + " is not recorded by the plant")
      << " at graph 0.5, graph 0.5 center\nset yrange [0:1]\nunset ytics\nplot NaN notitle\n"
         "unset label 100\nset yrange [*:*]\nset ytics\n";
}

void write_panel(std::ostream& out, const Fig6Plot& p, std::size_t panel) {
  write_panel_axes(out, p, panel);
  std::vector<std::string> lines = panel_lines(p, panel);
  if (lines.empty()) {
    write_empty_panel(out, kQuantities[panel]);
  } else {
    if (kQuantities[panel] == Quantity::Voltage) write_band(out, p, lines);
    out << "plot ";
    for (std::size_t l = 0; l < lines.size(); ++l) out << (l ? ", \\\n     " : "") << lines[l];
    out << "\n";
  }
  if (panel == 0) out << "unset label\n";
}

}  // namespace

Fig6Plot fig6_plot(const Table& plant, const Scenario& s, const TimeById& breaker_close_time_s, double v_star_v,
                   const std::vector<ClosingRecord>& closings) {
  if (plant.row_count() == 0) throw std::runtime_error(plant.source() + " has no rows: nothing to plot");
  Fig6Plot p;
  p.title = s.name;
  p.t_begin_s = plant.time_s(0);
  p.t_end_s = std::max(plant.time_s(plant.row_count() - 1), p.t_begin_s + 1e-3);
  p.v_star_v = v_star_v;
  for (const IbrConfig& i : s.ibrs) {
    Fig6Plot::Line line{ibr_label(i), {}};
    for (std::size_t k = 0; k < kQuantities.size(); ++k) line.channels[k] = find_channel(plant, i.id, kQuantities[k]);
    p.ibrs.push_back(line);
  }
  p.closings = grouped_closings(s, breaker_close_time_s, closings, p.t_end_s - p.t_begin_s);
  for (const ShortCircuitConfig& f : s.faults.shorts)
    p.shorts.push_back({"short at " + f.bus + " (" + phases_text(f) + ")", static_cast<double>(f.window.start_ns) * 1e-9,
                        static_cast<double>(f.window.end_ns) * 1e-9});
  return p;
}

std::string fig6_script(const Fig6Plot& plot) {
  std::ostringstream out;
  write_preamble(out, plot);
  for (std::size_t panel = 0; panel < kQuantities.size(); ++panel) write_panel(out, plot, panel);
  out << "\nunset multiplot\n";
  return out.str();
}

}  // namespace nmg::results
