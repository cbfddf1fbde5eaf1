#include "published_profile.hpp"

#include "nmg/powerflow/line_to_line.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace nmg::powerflow::testing {

std::vector<std::string> published_data_lines(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("cannot read " + csv.string());
  std::vector<std::string> out;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) header = false;
    else out.push_back(line);
  }
  return out;
}

std::vector<PublishedValue> read_published_profile(const std::filesystem::path& csv) {
  std::vector<PublishedValue> out;
  for (const std::string& line : published_data_lines(csv)) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (cells.size() < 7) throw std::runtime_error(csv.string() + ": short row '" + line + "'");
    for (int phase = 1; phase <= 3; ++phase) {
      const std::string& mag = cells[static_cast<std::size_t>(2 * phase - 1)];
      const std::string& ang = cells[static_cast<std::size_t>(2 * phase)];
      if (mag.empty()) continue;
      out.push_back({cells[0], phase, std::stod(mag), std::stod(ang)});
    }
  }
  return out;
}

namespace {

struct Solved {
  double v_pu, angle_deg;
};

Solved solved(const PowerFlowResult& r, const std::vector<LineToLineVoltage>& ll, const std::string& bus, int phase,
              bool line_to_line) {
  if (!line_to_line) {
    const NodeVoltage& v = r.at(bus, phase);
    return {v.magnitude_pu(), v.angle_deg()};
  }
  for (const LineToLineVoltage& v : ll)
    if (v.bus == bus && v.from_node == phase) return {v.magnitude_pu(), v.angle_deg()};
  throw std::out_of_range("no line-to-line voltage " + bus + " " + std::to_string(phase));
}

}  // namespace

Difference compare_profile(const PowerFlowResult& r, const std::vector<PublishedValue>& published,
                           const std::map<std::string, std::string>& bus_of, bool line_to_line,
                           double angle_reference_deg) {
  const std::vector<LineToLineVoltage> ll = line_to_line_voltages(r);
  Difference d;
  for (const PublishedValue& p : published) {
    const auto it = bus_of.find(p.node);
    const std::string bus = it == bus_of.end() ? p.node : it->second;
    if (bus.empty()) continue;
    const Solved s = solved(r, ll, bus, p.phase, line_to_line);
    const double signed_dv = s.v_pu - p.v_pu;
    const double signed_da = std::remainder(s.angle_deg - (p.angle_deg + angle_reference_deg), 360.0);
    d.each.push_back({p.node, p.phase, signed_dv, signed_da});
    const double dv = std::abs(signed_dv), da = std::abs(signed_da);
    const std::string at = p.node + "." + "abc"[p.phase - 1];
    if (dv > d.v_pu) d.v_pu = dv, d.v_at = at;
    if (da > d.angle_deg) d.angle_deg = da, d.angle_at = at;
    ++d.compared;
  }
  return d;
}

}  // namespace nmg::powerflow::testing
