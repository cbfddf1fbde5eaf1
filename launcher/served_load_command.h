#pragma once
// nmg served-load SCENARIO: the islanded served load of each microgrid, the
// paper's P* and Q* (Sec. IV), from the phasor power flow of the scenario's own
// EMT plant circuit (emt_plant/served_load.hpp). Prints a table and the ibrs:
// lines to paste into the scenario.
#include <string>

namespace nmg::launcher {

struct ServedLoadOptions {
  std::string scenario;
};

// Exit code: 0 printed, 2 bad input (a scenario without an EMT plant included).
int served_load_command(const ServedLoadOptions& opt);

}  // namespace nmg::launcher
