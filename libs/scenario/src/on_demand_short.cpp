#include "nmg/scenario/on_demand_short.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "nmg/core/input_error.h"

namespace nmg {

std::optional<std::size_t> fault_point_index(const Scenario& s, const std::string& bus) {
  std::string lower = bus;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return std::tolower(ch); });
  const auto& points = s.faults.fault_points;
  const auto at = std::find(points.begin(), points.end(), lower);
  if (at == points.end()) return std::nullopt;
  return static_cast<std::size_t>(at - points.begin());
}

OnDemandShort make_on_demand_short(const Scenario& s, const OnDemandShortOptions& o, const std::string& source) {
  OnDemandShort r;
  const std::optional<std::size_t> point = fault_point_index(s, o.bus);
  if (!point) {
    std::string declared;
    for (const std::string& b : s.faults.fault_points) declared += (declared.empty() ? "" : ", ") + b;
    throw InputError(source, "--bus",
                     "bus '" + o.bus + "' is not a fault point of this run: declare it in the scenario's "
                     "fault_points (its fault paths must be in the matrix from the start); declared: " +
                         (declared.empty() ? "none" : declared));
  }
  r.fault.bus = s.faults.fault_points[*point];
  if (const std::string problem = parse_phases(o.phases, r.fault); !problem.empty())
    throw InputError(source, "--phases", problem);
  if (!(o.r_ohm >= 0.0) || !std::isfinite(o.r_ohm)) throw InputError(source, "--r-ohm", "must be 0 or more");
  r.fault.r_ohm = o.r_ohm;
  if (o.r_ground_ohm) {
    if (!r.fault.grounded) throw InputError(source, "--r-ground-ohm", "not used by a fault without g");
    if (!(*o.r_ground_ohm >= 0.0) || !std::isfinite(*o.r_ground_ohm))
      throw InputError(source, "--r-ground-ohm", "must be 0 or more");
    r.fault.r_ground_ohm = *o.r_ground_ohm;
  }
  if (o.duration_s) {
    if (!(*o.duration_s > 0.0) || !std::isfinite(*o.duration_s))
      throw InputError(source, "--duration-s", "must be more than 0 s");
    r.duration_ns = static_cast<SimTimeNs>(std::llround(*o.duration_s * 1e9));
  }
  return r;
}

}  // namespace nmg
