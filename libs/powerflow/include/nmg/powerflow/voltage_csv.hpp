// Node voltages as CSV: `bus,phase,v_pu,angle_deg`, one row per node-phase, pu on the bus's
// nominal line-to-neutral base, phase = OpenDSS node number.
#pragma once

#include "nmg/powerflow/powerflow.hpp"

#include <filesystem>
#include <ostream>

namespace nmg::powerflow {

void write_voltage_csv(const PowerFlowResult& result, std::ostream& out);
// Throws std::runtime_error if the file cannot be written.
void write_voltage_csv(const PowerFlowResult& result, const std::filesystem::path& file);

}  // namespace nmg::powerflow
