#pragma once
// Helpers of the EMT plant tests: the plant at fixed references, fundamental phasors of its
// nodes, and the independent answer: the phasor power flow of the same network with each
// inverter replaced by an ideal source at its measured voltage behind its grid-side L_g.

#include <array>
#include <complex>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "nmg/emt_plant/emt_plant_model.hpp"
#include "nmg/powerflow/powerflow.hpp"

namespace nmg::emt_plant::test {

inline const std::filesystem::path kFeederFile =
    std::filesystem::path(NMG_SOURCE_DIR) / "configs" / "ieee123" / "IEEE123Master.dss";
inline constexpr std::int64_t kControlPeriod_ns = 11'100'000;
inline constexpr double kNominalOmega_rad_s = 2.0 * 3.141592653589793 * 60.0;

EmtPlantConfig test_config();

// Every IBR at (omega nominal, V nominal, delta_rad[ibr] or 0).
void apply_fixed_references(EmtPlantModel& plant, const std::map<std::uint16_t, double>& delta_rad = {});
// Whole control periods until at least `seconds` of simulated time have passed.
void run_for(EmtPlantModel& plant, double seconds);

using Phasors3 = std::array<std::complex<double>, 3>;  // phases a, b, c, peak, Re(X exp(j w t))

// Over `cycles` cycles of 60 Hz, one EMT step at a time, per IBR: the mean, least and largest
// measured P and frequency, and the fundamental phasors of its filter capacitor and PCC.
struct IbrAverages {
  double p_w = 0.0, f_hz = 0.0, f_min_hz = 1e9, f_max_hz = -1e9;
  Phasors3 capacitor_v{}, pcc_v{};
};
std::map<std::uint16_t, IbrAverages> average_over_cycles(EmtPlantModel& plant, int cycles);

// The independent answer: the plant's network (same file, taps, layout, breakers closed as
// listed) solved by the phasor power flow with constant-impedance loads, each IBR's filter
// capacitor replaced by three single-phase ideal sources at its measured phase voltages
// (unbalanced, as the inverter leaves them) behind R_g + j omega L_g: the power into L_g is
// what the inverter's meter measures.
struct PhasorAnswer {
  std::map<std::uint16_t, double> p_w;
  powerflow::PowerFlowResult flow;
};
// `config`: the plant's own (test_config() unless the test built another).
PhasorAnswer phasor_answer(const EmtPlantModel& plant, const std::map<std::uint16_t, IbrAverages>& measured,
                           const std::vector<std::string>& closed_breakers = {},
                           const EmtPlantConfig& config = test_config());

// Symmetrical components of three phase phasors: {zero, positive, negative}.
Phasors3 sequence_components(const Phasors3& abc);

void report(const std::string& what, double measured, const std::string& tolerance);

}  // namespace nmg::emt_plant::test
