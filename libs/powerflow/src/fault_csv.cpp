#include "nmg/powerflow/fault_csv.hpp"

#include <fstream>
#include <iomanip>
#include <numbers>
#include <stdexcept>

namespace nmg::powerflow {
namespace {

void write_row(std::ostream& out, const BusFault& f, const std::string& phases, const std::string& phase,
               std::complex<double> i) {
  // 0.1 mA and 0.00001 degrees: far below any tolerance used against them.
  out << f.bus << ',' << fault_kind_name(f.kind) << ',' << phases << ',' << phase << ',' << std::fixed
      << std::setprecision(4) << std::abs(i) << ',' << std::setprecision(5) << std::arg(i) * 180.0 / std::numbers::pi
      << '\n';
}

}  // namespace

const char* fault_kind_name(FaultKind kind) {
  switch (kind) {
    case FaultKind::three_phase: return "3ph";
    case FaultKind::line_to_line: return "ll";
    case FaultKind::line_to_ground: return "slg";
  }
  return "?";
}

void write_fault_csv(const ShortCircuitResult& result, std::ostream& out) {
  out << "bus,fault,phases,phase,i_a,angle_deg\n";
  for (const BusFault& f : result.faults) {
    std::string phases;
    for (int node : f.nodes) phases += (phases.empty() ? "" : ".") + std::to_string(node);
    for (std::size_t k = 0; k < f.nodes.size(); ++k) write_row(out, f, phases, std::to_string(f.nodes[k]), f.current_a[k]);
    if (f.kind == FaultKind::three_phase) write_row(out, f, phases, "pos", positive_sequence_a(f));
  }
}

void write_fault_csv(const ShortCircuitResult& result, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  write_fault_csv(result, out);
  if (!out) throw std::runtime_error("error writing " + file.string());
}

}  // namespace nmg::powerflow
