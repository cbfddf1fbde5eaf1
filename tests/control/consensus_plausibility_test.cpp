// The agents' plausibility guard (agents.paper.plausibility_guard): a working IBR's
// consensus sample passes, and each bound refuses a value just past it, naming it.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "nmg/control/consensus_plausibility.h"

namespace nmg::control {
namespace {

// The paper's IBR as paper_consensus_bounds makes them: 60 Hz, 5 % band, m = 1e-6, 1 MVA, Q* 200 kvar.
ConsensusBounds paper_bounds() {
  const double omega_star = 2.0 * std::numbers::pi * 60.0;
  return {.omega_star_rad_s = omega_star, .max_frequency_deviation = 0.05,
          .max_abs_omega_secondary_rad_s = 0.05 * omega_star + 2.0, .max_abs_q_ratio = 5.0, .s_rated_va = 1e6};
}

ConsensusData working_sample() {
  return {.ibr_id = 4, .omega_secondary_rad_s = 0.3, .q_ratio = 1.1, .theta_rad = -3.0, .omega_rad_s = 377.2,
          .p_star_islanded_w = 5e5, .q_star_islanded_var = -2.7e5, .s_rated_va = 1e6};
}

TEST(ConsensusPlausibility, AWorkingIbrsSamplePassesAndEachBoundRefusesItsOwnValue) {
  const ConsensusBounds b = paper_bounds();
  EXPECT_EQ(implausible(working_sample(), b), std::nullopt);
  const auto refused = [&](auto change) {
    ConsensusData c = working_sample();
    change(c);
    return implausible(c, b).value_or("");
  };
  EXPECT_NE(refused([](auto& c) { c.omega_secondary_rad_s = 0.05 * 2 * std::numbers::pi * 60 + 2.01; }).find("|Omega|"),
            std::string::npos);
  EXPECT_EQ(refused([](auto& c) { c.omega_secondary_rad_s = -20.8; }), "");  // 18.85 + 2 = 20.85 rad/s
  EXPECT_NE(refused([](auto& c) { c.omega_rad_s = 377.0 * 1.06; }).find("PCC frequency"), std::string::npos);
  EXPECT_NE(refused([](auto& c) { c.q_ratio = -5.01; }).find("|Q/Q*|"), std::string::npos);
  EXPECT_NE(refused([](auto& c) { c.theta_rad = 3.2; }).find("|theta|"), std::string::npos);
  EXPECT_NE(refused([](auto& c) { c.p_star_islanded_w = 1.1e6; }).find("|P*|"), std::string::npos);
  EXPECT_NE(refused([](auto& c) { c.q_star_islanded_var = -1.1e6; }).find("|Q*|"), std::string::npos);
  EXPECT_NE(refused([](auto& c) { c.s_rated_va = 0.0; }).find("rating"), std::string::npos);
  EXPECT_NE(refused([](auto& c) { c.s_rated_va = 1.01e6; }).find("rating"), std::string::npos);  // a scaled rating
  EXPECT_NE(refused([](auto& c) { c.q_ratio = std::nan(""); }).find("non-finite"), std::string::npos);
}

}  // namespace
}  // namespace nmg::control
