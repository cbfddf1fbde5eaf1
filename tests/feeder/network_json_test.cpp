// export-network: the JSON rebuilds the same circuit, and it carries the feeder's known totals.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "feeder_test_support.hpp"
#include "nmg/feeder/network_json.hpp"
#include "nmg/feeder/nmg_network.hpp"
#include "nmg/feeder/steady_state.hpp"
#include "nmg/powerflow/powerflow.hpp"

namespace nmg::feeder::test {
namespace {

std::string to_json(const CircuitDescription& d) {
  std::ostringstream out;
  write_network_json(d, out);
  return out.str();
}

CircuitDescription from_json(const std::string& text) {
  std::istringstream in(text);
  return read_network_json(in);
}

TEST(NetworkJson, RebuiltCircuitGivesTheSameSolution) {
  const NmgNetwork nmg = build_nmg_network(ieee123_at_published_taps(), ieee123_nmg7_layout());
  AssembledCircuit original = build_emt_circuit(nmg.network);
  AssembledCircuit rebuilt = build_emt_circuit(from_json(to_json(original.description)));
  ASSERT_EQ(rebuilt.description.nodes().size(), original.description.nodes().size());
  // Written again, the rebuilt description is the same document.
  EXPECT_EQ(to_json(rebuilt.description), to_json(original.description));

  const powerflow::PowerFlowResult pf =
      powerflow::solve(phasor_equivalent_network(nmg.network), {.constant_impedance_loads = true});
  const std::vector<std::complex<double>> v0 = steady_state_phasors(original.description, pf);
  emt::Simulation a(std::move(original.circuit), {.step_s = kStep_s});
  emt::Simulation b(std::move(rebuilt.circuit), {.step_s = kStep_s});
  a.initialize_from_phasors(v0, 60.0);
  b.initialize_from_phasors(v0, 60.0);
  // A breaker event on both, so that switch states and parameters are exercised too.
  a.set_switch(original.switch_named("sw2"), true);
  b.set_switch(rebuilt.switch_named("sw2"), true);
  double worst_v = 0.0;
  for (int k = 0; k < 1000; ++k) {
    a.step();
    b.step();
    for (std::size_t n = 0; n < a.solution().size(); ++n) worst_v = std::max(worst_v, std::abs(a.solution()[n] - b.solution()[n]));
  }
  // Doubles are written with 17 significant digits, so the rebuilt circuit is the same to the bit.
  report("JSON round trip, largest difference of any unknown over 1000 steps", worst_v, 0.0);
  EXPECT_EQ(worst_v, 0.0);
}

// Analytic property of the document itself, read with a plain JSON parser: the loads' parallel
// R and L at the IEEE rated voltages draw the
// feeder's published totals, 3490 kW and 1920 kvar; the capacitors give 600 + 3 x 50 kvar.
TEST(NetworkJson, LoadAdmittancesGiveThePublishedFeederTotals) {
  const nlohmann::json doc = nlohmann::json::parse(to_json(describe_network(ieee123_at_published_taps())));
  const double omega = 2.0 * std::numbers::pi * doc["frequency_hz"].get<double>();
  double p_w = 0.0, q_var = 0.0, q_cap_var = 0.0;
  for (const nlohmann::json& s : doc["shunts"]) {
    for (std::size_t k = 0; k < s["from"].size(); ++k) {
      const bool to_ground = s["to"][k] == "ground";
      if (s["kind"] == "capacitor") {
        // Capacitors are rated 2.402 kV per phase (C83: 4.16 kV / sqrt(3)).
        q_cap_var += omega * s["c_f"][k].get<double>() * 2401.8 * 2401.8;
        continue;
      }
      // IEEE 123 ratings: single-phase wye loads 2.4 kV, three-phase wye 4.16 kV line-to-line
      // (4.16 / sqrt(3) per phase), delta 4.16 kV.
      const double v = !to_ground ? 4160.0 : s["from"].size() == 3 ? 4160.0 / std::sqrt(3.0) : 2400.0;
      if (!s["r_ohm"][k].is_null()) p_w += v * v / s["r_ohm"][k].get<double>();
      if (!s["l_h"][k].is_null()) q_var += v * v / (omega * s["l_h"][k].get<double>());
    }
  }
  // Only rounding: G = P / V^2 and back.
  EXPECT_NEAR(p_w, 3490e3, 1e-9 * 3490e3);
  EXPECT_NEAR(q_var, 1920e3, 1e-9 * 1920e3);
  // 2.402 vs 2.4018 kV: 2e-4 relative.
  EXPECT_NEAR(q_cap_var, 750e3, 5e-4 * 750e3);
}

TEST(NetworkJson, UnknownNodeIsNamedWithItsPath) {
  nlohmann::json doc = nlohmann::json::parse(to_json(describe_network(ieee123_at_published_taps())));
  doc["lines"][0]["to"][0] = "nowhere.1";
  try {
    from_json(doc.dump());
    FAIL() << "expected an error";
  } catch (const NetworkJsonError& e) {
    EXPECT_NE(std::string(e.what()).find("/lines/0/to/0: node \"nowhere.1\" is not in /nodes"), std::string::npos) << e.what();
  }
}

TEST(NetworkJson, WrongMatrixSizeAndWrongFormatAreErrors) {
  nlohmann::json doc = nlohmann::json::parse(to_json(describe_network(ieee123_at_published_taps())));
  nlohmann::json bad = doc;
  bad["lines"][1]["r_ohm"].erase(0);
  EXPECT_THROW(from_json(bad.dump()), NetworkJsonError);
  bad = doc;
  bad["format"] = "something-else";
  EXPECT_THROW(from_json(bad.dump()), NetworkJsonError);
  EXPECT_THROW(from_json("{ not json"), NetworkJsonError);
}

}  // namespace
}  // namespace nmg::feeder::test
