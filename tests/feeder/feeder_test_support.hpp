#pragma once
// Helpers shared by the feeder tests: the IEEE 123 feeder at its published taps, fundamental
// phasors of an EMT run, and their deviation from the phasor solution.

#include <complex>
#include <filesystem>
#include <string>
#include <vector>

#include "nmg/emt/simulation.hpp"
#include "nmg/feeder/circuit_description.hpp"
#include "nmg/feeder/nmg_layout.hpp"
#include "nmg/network/network.hpp"

namespace nmg::feeder::test {

inline const std::filesystem::path kFeederFile =
    std::filesystem::path(NMG_SOURCE_DIR) / "configs" / "ieee123" / "IEEE123Master_IEEElengths.dss";

// The plant's step; 3 cycles of 60 Hz are exactly 2500 steps of 20 us.
inline constexpr double kStep_s = 20e-6;
inline constexpr int kThreeCycles = 2500;

// IEEE 123 (IEEE line lengths) with the regulators at the taps the IEEE document publishes.
network::Network ieee123_at_published_taps();

// The project's partition, configs/ieee123/nmg7_layout.yaml, as its reader loads it.
NmgLayout ieee123_nmg7_layout();

// Runs `steps` steps (whole cycles) and returns the fundamental phasor of every node (peak).
std::vector<std::complex<double>> run_and_take_phasors(emt::Simulation& sim, int steps);

struct Deviation {
  double worst = 0.0;  // largest |V_emt - V_ref| / |V_ref|
  std::string where;   // node name
  int nodes = 0;       // node-phases compared
};
// Over every node of a bus (source internal nodes excluded).
Deviation worst_deviation(const CircuitDescription& circuit, const std::vector<std::complex<double>>& got,
                          const std::vector<std::complex<double>>& want);

void report(const std::string& what, double measured, double tolerance, const std::string& where = "");

}  // namespace nmg::feeder::test
