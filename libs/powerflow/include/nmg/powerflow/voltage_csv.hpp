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

// Line-to-line voltages (line_to_line.hpp) as CSV: `bus,phases,v_pu,angle_deg`, phases "1-2",
// "2-3" or "3-1", pu on the bus's nominal line-to-line base.
void write_line_to_line_csv(const PowerFlowResult& result, std::ostream& out);
void write_line_to_line_csv(const PowerFlowResult& result, const std::filesystem::path& file);

}  // namespace nmg::powerflow
