// The protection coordination study's findings (docs/protection.md, "Coordination over fault
// locations"), checked case by case in runs of their own and against an answer computed
// here, not read from the study's table: which ties a fault's microgrid has comes from the
// scenario's breakers (mg_a, mg_b) and the brief's partition, and which relays must trip
// from the currents their own relays measured (relay<b>.csv current_a) held against the
// settings of docs/protection.md. In-process, averaged inverters, one short each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "nmg_process.h"

namespace nmg::test {
namespace {

constexpr double kFaultAtS = 7.5;      // configs/ieee123_nmg7_coordination.yaml: every tie closed by 6.40 s
constexpr double kFaultUntilS = 7.65;  // long enough for the 50 ms definite-time element, and cheap
constexpr double kPickupA = 208.0, kDefinitePickupA = 417.0;  // relays.paper.overcurrent defaults
constexpr double kDefiniteDelayS = 0.050;

// The brief's partition (section 3) for the buses used here, and each microgrid's ties as the
// scenario's breakers join them: 1 MG1-MG2, 2 MG1-MG4, 3 MG2-MG3, 4 MG4-MG5, 5 MG5-MG6, 6 MG5-MG7.
int mg_of(const std::string& bus) {
  static const std::map<std::string, int> mg{{"7", 1}, {"29", 2}, {"49", 3}, {"152", 4}, {"67", 5}, {"87", 6}, {"108", 7}};
  return mg.at(bus);
}
std::set<int> ties_of_mg(int mg) {
  static const std::map<int, std::pair<int, int>> joins{{1, {1, 2}}, {2, {1, 4}}, {3, {2, 3}},
                                                        {4, {4, 5}}, {5, {5, 6}}, {6, {5, 7}}};
  std::set<int> out;
  for (const auto& [tie, sides] : joins)
    if (sides.first == mg || sides.second == mg) out.insert(tie);
  return out;
}

struct Outcome {
  std::map<int, double> trip_s;       // tie -> time of its protection trip
  std::map<int, std::vector<std::pair<double, double>>> current;  // tie -> (time, A) during the fault
};

Outcome run_fault(const std::string& bus, const std::string& phases) {
  const std::string name = "coord_" + bus + "_" + phases;
  const std::string out = fresh_dir(name);
  std::ostringstream overrides;
  overrides << "plant: {emt: {feeder: " << source_path("configs/ieee123/IEEE123Master.dss") << "}}\n"
            << "time: {duration_s: 7.7}\n"
            << "faults:\n  - {short: {bus: \"" << bus << "\", phases: " << phases << ", r_ohm: 0.01}, at_s: " << kFaultAtS
            << ", until_s: " << kFaultUntilS << "}\n";
  const std::string scenario =
      scenario_extending(source_path("configs/ieee123_nmg7_coordination.yaml"), name + ".yaml", overrides.str());
  const Finished f = run_nmg({"run", scenario, "--in-process", "--out", out, "--quiet"}, std::chrono::seconds(300));
  EXPECT_EQ(f.exit_code, 0) << f.stderr_text;
  Outcome o;
  const std::vector<EventRow> ev = event_rows(out);
  for (int b = 1; b <= 6; ++b) {
    const double t = first_event(ev, "plant", "breaker_tripped", "breaker " + std::to_string(b) + ": protection", kFaultAtS);
    if (std::isfinite(t)) o.trip_s[b] = t;
    EXPECT_TRUE(std::isinf(first_event(ev, "plant", "breaker_opened", "breaker " + std::to_string(b), kFaultAtS)));
    const auto rows = csv_rows(out + "/relay" + std::to_string(b) + ".csv");
    std::vector<std::string> header;
    std::stringstream h(rows.front());
    for (std::string c; std::getline(h, c, ',');) header.push_back(c);
    const auto col = static_cast<std::size_t>(std::find(header.begin(), header.end(), "current_a") - header.begin());
    for (std::size_t r = 1; r < rows.size(); ++r) {
      std::vector<double> v;
      std::stringstream line(rows[r]);
      for (std::string c; std::getline(line, c, ',');) v.push_back(std::stod(c));
      if (v[1] >= kFaultAtS && v[1] <= kFaultUntilS) o.current[b].push_back({v[1], v[col]});
    }
  }
  return o;
}

// From the measured currents alone: the definite-time element must have operated on a tie
// whose current was above its pickup on every tick of the delay before it tripped, and no
// element can operate on a tie that never passed the lower (inverse-time) pickup.
void expect_trips_follow_the_currents(const Outcome& o) {
  for (const auto& [tie, samples] : o.current) {
    double largest = 0.0;
    for (const auto& [t, i] : samples)
      if (!o.trip_s.count(tie) || t < o.trip_s.at(tie)) largest = std::max(largest, i);
    if (largest < kPickupA) {
      EXPECT_FALSE(o.trip_s.count(tie)) << "tie " << tie << " tripped at " << largest << " A";
    }
    if (!o.trip_s.count(tie)) continue;
    const double t_trip = o.trip_s.at(tie);
    for (const auto& [t, i] : samples) {
      if (t >= t_trip - kDefiniteDelayS && t < t_trip) {
        EXPECT_GT(i, kDefinitePickupA) << "tie " << tie << " at " << t;
      }
    }
  }
}

std::set<int> tripped(const Outcome& o) {
  std::set<int> out;
  for (const auto& [tie, t] : o.trip_s) out.insert(tie);
  return out;
}

// A case of the study: the ties its relays trip against the selective answer (the faulted
// microgrid's own ties), with what the study found beyond it.
struct Case {
  std::string bus, phases;
  std::set<int> outside_zone;  // ties that trip although the fault is not in a microgrid they join
  std::set<int> missing;       // ties of the faulted microgrid that do not trip
};

void PrintTo(const Case& c, std::ostream* os) { *os << "bus " << c.bus << " " << c.phases; }

class Coordination : public ::testing::TestWithParam<Case> {};

TEST_P(Coordination, TheRelaysTripWhatTheirCurrentsDictateAndTheStudyFound) {
  const Case& c = GetParam();
  const Outcome o = run_fault(c.bus, c.phases);
  expect_trips_follow_the_currents(o);
  std::set<int> want = ties_of_mg(mg_of(c.bus));
  for (int t : c.missing) want.erase(t);
  want.insert(c.outside_zone.begin(), c.outside_zone.end());
  EXPECT_EQ(tripped(o), want) << c.bus << " " << c.phases;
  // Every trip is the definite-time element's: within the fault, at the same tick.
  for (const auto& [tie, t] : o.trip_s) EXPECT_LT(t - kFaultAtS, 0.1) << "tie " << tie;
}

INSTANTIATE_TEST_SUITE_P(
    FaultLocations, Coordination,
    ::testing::Values(
        // MG1, SLG: its ties 13-18 and 13-152 trip, and 60-160 too: MG5-MG7's contribution
        // passes through MG4 above the definite-time pickup, so MG4 is cut off unfaulted.
        Case{"7", "ag", {4}, {}},
        // MG4, three-phase: both of its ties and no other (the study's selective rows).
        Case{"152", "abc", {}, {}},
        // MG5, SLG: 13-152 trips outside the zone, and the single-inverter ties to MG6 and MG7
        // (72-76, 97-197: 340 A, below the definite-time pickup, too briefly for the
        // inverse-time one) stay closed, so MG6 and MG7 feed the fault until it clears.
        Case{"67", "ag", {2}, {5, 6}}),
    [](const ::testing::TestParamInfo<Case>& p) { return "Bus" + p.param.bus + "_" + p.param.phases; });

}  // namespace
}  // namespace nmg::test
