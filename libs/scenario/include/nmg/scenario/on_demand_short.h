#pragma once
// An on-demand short (`nmg fault DIR short ...`, docs/faults.md "On demand"): the fault as the
// scenario's `short:` entries describe one, and how long it lasts from the tick the plant
// takes it. Its bus must be one of the scenario's `fault_points`: those fault paths are in
// the plant's matrix from the start, so no request changes the matrix's pattern.
#include <cstddef>
#include <optional>
#include <string>

#include "nmg/scenario/scenario.h"

namespace nmg {

struct OnDemandShort {
  ShortCircuitConfig fault;  // bus, phases, resistances; the window is the plant's to set
  std::optional<SimTimeNs> duration_ns;  // unset: to the end of the run (only a breaker clears it)
};

// Where `bus` (any case) is in the scenario's fault_points, if it is.
std::optional<std::size_t> fault_point_index(const Scenario& s, const std::string& bus);

struct OnDemandShortOptions {
  std::string bus{}, phases{};
  double r_ohm = 0.0;
  std::optional<double> r_ground_ohm{};
  std::optional<double> duration_s{};
};

// The request checked against the run's scenario. InputError naming `source` and the option
// (--bus, --phases, --r-ohm, --r-ground-ohm, --duration-s): an undeclared bus (declare it in
// fault_points), bad phases, a negative resistance, r_ground without g, a duration not > 0.
// The phases the bus has are the plant's to check (it refuses with a short_refused event).
OnDemandShort make_on_demand_short(const Scenario& s, const OnDemandShortOptions& o, const std::string& source);

}  // namespace nmg
