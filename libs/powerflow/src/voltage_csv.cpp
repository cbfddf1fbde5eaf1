#include "nmg/powerflow/voltage_csv.hpp"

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

void write_voltage_csv(const PowerFlowResult& result, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  write_voltage_csv(result, out);
  if (!out) throw std::runtime_error("error writing " + file.string());
}

}  // namespace nmg::powerflow
