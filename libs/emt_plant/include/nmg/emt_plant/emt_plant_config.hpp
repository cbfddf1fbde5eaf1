#pragma once
// What the EMT plant is built from. Every number carries its unit, default and source; the
// scenario (the lead's YAML) fills the same struct.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "nmg/control/paper_parameters.h"
#include "nmg/emt/simulation.hpp"
#include "nmg/feeder/inverter_slot.hpp"
#include "nmg/feeder/nmg_layout.hpp"
#include "nmg/inverter/grid_forming_inverter.hpp"
#include "nmg/inverter/inverter_params.hpp"
#include "nmg/emt_plant/short_circuit.hpp"
#include "nmg/emt_plant/waveform_probe.hpp"
#include "nmg/network/regulators.hpp"

namespace nmg::emt_plant {

// Regulator taps the IEEE 123 document publishes for its base case (steps from neutral,
// network::kIeee123PublishedTaps). The feeder's own
// grid-connected operating point, used as the default fixed taps of the islanded NMG too
// (a choice: the paper gives no taps; the scenario may override them).
network::TapSteps published_regulator_taps();

// Which microgrid's inverter slot an IBR occupies.
struct IbrPlacement {
  std::uint16_t ibr_id = 0;  // the agent's id on the topics (1..)
  std::string microgrid;     // layout name, "mg1"
};

struct EmtPlantConfig {
  // OpenDSS master file of the feeder; a relative path is taken from the working directory.
  std::filesystem::path feeder_master_file = "configs/ieee123/IEEE123Master.dss";
  network::TapSteps regulator_taps = published_regulator_taps();
  // The NMG layout (a layout file, nmg/scenario/layout_loader.h); use_layout fills ibrs and
  // breaker_ids from it.
  feeder::NmgLayout layout;
  // The slots' other options (docs/feeder.md); their transformers are the layout's.
  // stub_sources is ignored: the plant always puts its inverters in the slots.
  feeder::SlotOptions slot{};
  // EMT step, ns. Must divide control_period_ns. 20 us: the averaged bridge's default
  // (docs/inverter.md); use 5 us (5'000) for the switching bridge (20 steps per 10 kHz carrier).
  std::int64_t emt_step_ns = 20'000;
  // Control period, ns (the paper's 11.1 ms); advance() accepts any whole number of steps,
  // this one is checked at construction because the lockstep clock uses it.
  std::int64_t control_period_ns = control::paper::kControlPeriodNs;
  inverter::BridgeModel bridge = inverter::BridgeModel::averaged;
  inverter::InverterParams inverter{};  // docs/inverter.md: every field with its source
  std::vector<IbrPlacement> ibrs;
  std::vector<std::string> breaker_ids;  // breaker id k -> entry k - 1, a layout breaker's name
  // Below this KLU reciprocal condition estimate the matrix counts as singular (nmg_emt default).
  double min_rcond = 1e-10;
  // The step across a breaker operation (nmg_emt default: critical damping adjustment).
  emt::SwitchingDamping switching_damping = emt::SwitchingDamping::critical_damping_adjustment;
  WaveformRequest waveforms{};  // raw node voltages on request; none by default
  std::vector<ShortCircuit> shorts;  // electrical faults, each in the matrix from the start
  std::vector<std::string> fault_points;  // buses that can take an on-demand short, lower case

  // Takes the layout, with IBR k + 1 in microgrid k (every slot taken) and breaker id k + 1
  // the layout's breaker k: the layout's order is the topics' ids.
  void use_layout(feeder::NmgLayout nmg_layout);

  // Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

}  // namespace nmg::emt_plant
