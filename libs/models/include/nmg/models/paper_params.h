#pragma once
// The paper's controller and relay parameters from the scenario sections
// agents.paper and relays.paper (docs/scenario.md). Every field defaults to
// the control library's value (paper Table II or the brief), so the scenario
// names only what it changes. Errors are InputError naming file and field.
#include <cstdint>

#include "nmg/control/ibr_controller.h"
#include "nmg/control/overcurrent_50_51.h"
#include "nmg/control/relay_logic.h"
#include "nmg/scenario/scenario.h"
#include "nmg/sim/closing_record.h"

namespace nmg::models {

// Parameters of IBR ibr_id's controller; its MG id is the IBR's microgrid.
control::IbrControllerParams paper_controller_params(const Scenario& s, std::uint16_t ibr_id);

// Where an agent learns the islanded setpoints and ratings of the MGs of its cluster for the
// hand-over at connection (paper Sec. IV allows both): `consensus`, only from the consensus
// samples it receives (its communication neighbours); or `scenario`, every MG's values
// preloaded from the scenario ("determined by the operator at the tertiary level
// beforehand"), as a cluster can reach beyond one communication hop.
enum class SetpointSource { consensus, scenario };
SetpointSource paper_setpoint_source(const Scenario& s);

control::RelayLogicParams paper_relay_params(const Scenario& s);

// The relays' overcurrent protection (relays.paper.overcurrent; docs/protection.md gives
// the reasons). Phase pickup: 1.5 x the rated current of one 1 MVA IBR at 4.16 kV
// (139 A): the 125-150 % of full load that phase-overcurrent practice sets (IEEE Std 242),
// with full load taken as what one MG's inverter can push through a tie.
inline constexpr double kDefaultPickupA = 208.0;
inline constexpr double kDefaultTimeDial = 0.05;  // IEC standard inverse
// Definite time: 3 x 139 A, above what the inverters give a remote fault through a
// tie; 50 ms, three cycles, under the 100 ms a feeder fault lasts in the fault case.
inline constexpr double kDefaultDefinitePickupA = 417.0;
inline constexpr control::Nanoseconds kDefaultDefiniteDelayNs = 50'000'000;
control::OvercurrentParams paper_relay_protection(const Scenario& s);

// The scenario's Table I limits (agents.paper.sync_check, or the paper's when
// absent) as limits across a breaker, for the closing records' verdict.
sim::ClosingLimits table1_closing_limits(const Scenario& s);

// Microgrid ids run 1..mg_count() in the control library's tables.
std::size_t mg_count(const Scenario& s);

}  // namespace nmg::models
