// Fault currents as CSV: `bus,fault,phases,phase,i_a,angle_deg`, one row per faulted phase of
// every fault, plus a `pos` row per three-phase fault with its positive-sequence current.
// Format: docs/faultstudy.md.
#pragma once

#include "nmg/powerflow/short_circuit.hpp"

#include <filesystem>
#include <ostream>

namespace nmg::powerflow {

// "3ph", "ll" or "slg".
const char* fault_kind_name(FaultKind kind);

void write_fault_csv(const ShortCircuitResult& result, std::ostream& out);
// Throws std::runtime_error if the file cannot be written.
void write_fault_csv(const ShortCircuitResult& result, const std::filesystem::path& file);

}  // namespace nmg::powerflow
