#pragma once
// fig6.gp: a gnuplot script drawing the paper's Fig. 6 for one run, five
// stacked panels over a shared time axis (P in kW, f in Hz, Q in kvar, V in
// V peak with V* +-5 %, the phase theta in deg), one line per IBR, a dashed
// vertical line at each breaker closing, a shaded band over each electrical short. It reads fig6.csv
// (fig6_data.h: plant.csv's plotted columns) by column name, so a user can edit it and re-run it in
// the run folder (`gnuplot fig6.gp`).
// A quantity the plant does not record leaves its panel empty, marked so.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "nmg/results/channels.h"
#include "nmg/results/closings.h"
#include "nmg/results/first_times.h"
#include "nmg/scenario/scenario.h"

namespace nmg::results {

struct Fig6Plot {
  struct Line {
    std::string label;
    std::array<std::optional<Channel>, kQuantities.size()> channels;  // by panel, kQuantities order
  };
  struct Mark {
    std::string label;
    double time_s = 0;
  };
  std::string title;
  std::string data_file = "fig6.csv";  // written by write_fig6_data
  std::string png_file = "fig6.png";
  double t_begin_s = 0, t_end_s = 0;
  double v_star_v = 0;
  std::vector<Line> ibrs;
  std::vector<Mark> closings;  // grouped: closings too close to tell apart share one label
  struct Span {
    std::string label;
    double from_s = 0, to_s = 0;
  };
  std::vector<Span> shorts;  // the scenario's electrical faults (faults[].short)
};

// What to draw for this run; throws std::runtime_error if plant.csv has no rows. `closings`
// (closings.csv) adds the later closings of each breaker (a reclosing after a trip) to its
// first one from breaker_close_time_s.
Fig6Plot fig6_plot(const Table& plant, const Scenario& s, const TimeById& breaker_close_time_s, double v_star_v,
                   const std::vector<ClosingRecord>& closings = {});
std::string fig6_script(const Fig6Plot& plot);

}  // namespace nmg::results
