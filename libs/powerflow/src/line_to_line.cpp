#include "nmg/powerflow/line_to_line.hpp"

#include <cmath>
#include <numbers>

namespace nmg::powerflow {

double LineToLineVoltage::magnitude_pu() const { return base_ll_volt > 0.0 ? std::abs(v_volt) / base_ll_volt : 0.0; }
double LineToLineVoltage::angle_deg() const { return std::arg(v_volt) * 180.0 / std::numbers::pi; }

std::vector<LineToLineVoltage> line_to_line_voltages(const PowerFlowResult& result) {
  std::vector<LineToLineVoltage> out;
  const auto& v = result.voltages;
  for (std::size_t first = 0; first < v.size();) {
    std::size_t end = first;  // the rows of one bus are adjacent
    const NodeVoltage* phase[4] = {nullptr, nullptr, nullptr, nullptr};
    for (; end < v.size() && v[end].bus == v[first].bus; ++end)
      if (v[end].node >= 1 && v[end].node <= 3) phase[v[end].node] = &v[end];
    for (int from = 1; from <= 3; ++from) {
      const int to = from % 3 + 1;
      if (phase[from] == nullptr || phase[to] == nullptr) continue;
      out.push_back({v[first].bus, from, to, phase[from]->v_volt - phase[to]->v_volt,
                     phase[from]->base_ln_volt * std::sqrt(3.0), phase[from]->energized});
    }
    first = end;
  }
  return out;
}

}  // namespace nmg::powerflow
