#include "nmg/powerflow/voltage_csv.hpp"

#include "nmg/powerflow/line_to_line.hpp"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace nmg::powerflow {

void write_voltage_csv(const PowerFlowResult& result, std::ostream& out) {
  out << "bus,phase,v_pu,angle_deg\n";
  // 7 decimals in pu (0.1 ppm) and 5 in degrees: well below any tolerance used against them.
  for (const NodeVoltage& v : result.voltages) {
    out << v.bus << ',' << v.node << ',' << std::fixed << std::setprecision(7) << v.magnitude_pu() << ','
        << std::setprecision(5) << (v.energized ? v.angle_deg() : 0.0) << '\n';
  }
}

namespace {

template <class Write>
void write_file(const std::filesystem::path& file, Write write) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  write(out);
  if (!out) throw std::runtime_error("error writing " + file.string());
}

}  // namespace

void write_voltage_csv(const PowerFlowResult& result, const std::filesystem::path& file) {
  write_file(file, [&](std::ostream& out) { write_voltage_csv(result, out); });
}

void write_line_to_line_csv(const PowerFlowResult& result, std::ostream& out) {
  out << "bus,phases,v_pu,angle_deg\n";
  for (const LineToLineVoltage& v : line_to_line_voltages(result)) {
    out << v.bus << ',' << v.from_node << '-' << v.to_node << ',' << std::fixed << std::setprecision(7)
        << v.magnitude_pu() << ',' << std::setprecision(5) << (v.energized ? v.angle_deg() : 0.0) << '\n';
  }
}

void write_line_to_line_csv(const PowerFlowResult& result, const std::filesystem::path& file) {
  write_file(file, [&](std::ostream& out) { write_line_to_line_csv(result, out); });
}

}  // namespace nmg::powerflow
