#pragma once
// The declarations of the scenario's own parameters (time, communication, dds, security, hosts,
// plant.standin, plant.command_limits, output): one place each for the key,
// unit, range, meaning and (through the struct) default. The model sections'
// tables live with the models (libs/models, model_parameters.h).
#include "nmg/scenario/parameter_table.h"
#include "nmg/scenario/scenario.h"

namespace nmg {

const params::Table<TimeConfig>& time_parameters();
const params::Table<CommunicationConfig>& communication_parameters();
const params::Table<DdsConfig>& dds_parameters();
const params::Table<SecurityConfig>& security_parameters();
const params::Table<HostsConfig>& hosts_parameters();
const params::Table<StandinConfig>& standin_parameters();
const params::Table<CommandLimits>& command_limit_parameters();
const params::Table<Scenario>& output_parameters();

// The docs' rows of every table above, prefixed with their section's path.
std::vector<params::DocRow> scenario_doc_rows(const std::string& section);

}  // namespace nmg
