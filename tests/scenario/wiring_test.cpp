#include <set>

#include <gtest/gtest.h>

#include "nmg/scenario/scenario_loader.h"
#include "nmg/scenario/wiring.h"

namespace nmg {
namespace {

// The brief's breakers (section 3): MG1-MG2, MG1-MG4, MG2-MG3, MG4-MG5, MG5-MG6, MG5-MG7.
TEST(Wiring, FollowsTheBriefsBreakerTopology) {
  const Scenario s = load_scenario(NMG_SOURCE_DIR "/configs/standin_7mg.yaml");
  const Wiring w = make_wiring(s);
  EXPECT_EQ(w.comm_neighbours(5), (std::vector<std::uint16_t>{4, 6, 7}));
  EXPECT_EQ(w.physical_neighbours(1), (std::vector<std::uint16_t>{2, 4}));
  EXPECT_EQ(w.relay_inputs(6), (std::vector<std::uint16_t>{5, 7}));
  EXPECT_EQ(w.relays_reading(5), (std::vector<std::uint16_t>{4, 5, 6}));
  EXPECT_EQ(w.all_agents, 0x7Fu);
  EXPECT_EQ(w.all_relays, 0x3Fu);
}

TEST(Wiring, ParticipantIdsAreDistinctAndDense) {
  const Scenario s = load_scenario(NMG_SOURCE_DIR "/configs/standin_7mg.yaml");
  const Wiring w = make_wiring(s);
  std::vector<int> ids{w.participant_index({Role::Launcher, 0}), w.participant_index({Role::Plant, 0})};
  for (const auto& i : s.ibrs) ids.push_back(w.participant_index({Role::Agent, i.id}));
  for (const auto& b : s.breakers) ids.push_back(w.participant_index({Role::Relay, b.id}));
  std::sort(ids.begin(), ids.end());
  for (int k = 0; k < static_cast<int>(ids.size()); ++k) EXPECT_EQ(ids[k], k);
  EXPECT_EQ(w.participant_count(), 15);
}

// A replacement never reuses a live or dead participant's id (and so its ports),
// and unicast discovery reaches every id a run can use.
TEST(Wiring, ReplacementSlotsHaveIdsOfTheirOwnWithinTheDiscoveryRange) {
  const Scenario s = load_scenario(NMG_SOURCE_DIR "/configs/standin_7mg.yaml");
  const Wiring w = make_wiring(s);
  std::set<int> ids;
  for (int slot = 0; slot < Wiring::kReplacementIds; ++slot) {
    const int id = w.replacement_participant_index(slot);
    EXPECT_GE(id, 15);
    EXPECT_LT(id, w.discovery_range());
    ids.insert(id);
  }
  EXPECT_EQ(static_cast<int>(ids.size()), Wiring::kReplacementIds);
  EXPECT_THROW(w.replacement_participant_index(Wiring::kReplacementIds), std::out_of_range);
}

}  // namespace
}  // namespace nmg
