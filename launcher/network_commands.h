#pragma once
// `nmg powerflow`, `nmg faultstudy` and `nmg export-network`: the feeder on its own, without a run.
#include <string>

namespace nmg::launcher {

struct FeederOptions {
  std::string feeder;        // OpenDSS master file
  std::string taps;          // e.g. "creg1a=7,creg2a=-1"; empty: the file's own taps
  std::string out;           // output file
  bool constant_impedance = false;  // powerflow: every load as constant Z (what the EMT solves)
  bool line_to_line = false;        // powerflow: V_12, V_23, V_31 per bus instead of each phase to ground
  std::string layout;               // export: the islanded NMG of this layout file, with its inverter slots
  double r_fault_ohm = 0.0;         // faultstudy: from each faulted phase to the fault point
};

// Exit code: 0 written, 2 bad input (file, line or field named), 1 failed.
int powerflow_command(const FeederOptions& opt);
int faultstudy_command(const FeederOptions& opt);
int export_network_command(const FeederOptions& opt);
// `nmg validate LAYOUT --feeder FEEDER`: the layout file against the feeder (docs/feeder.md,
// "Checks"); every problem on its own line, at its field of the layout file.
int validate_layout_command(const std::string& layout_file, const std::string& feeder_file);

}  // namespace nmg::launcher
