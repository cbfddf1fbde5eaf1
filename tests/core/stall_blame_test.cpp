// Whom the plant drops when a tick stalls: the process whose answer or sample
// is missing, not the one left waiting for it.
#include <gtest/gtest.h>

#include <map>

#include "nmg/core/stall_blame.h"

namespace nmg {
namespace {

constexpr Tick kTick = 92;
constexpr IdMask kAllAgents = id_bit(1) | id_bit(2) | id_bit(3);

struct Reports {
  std::map<ProcessId, FollowerReport> of;
  std::vector<StallBlame> blame(IdMask waiting_agents, IdMask waiting_relays, IdMask live = kAllAgents) const {
    return blame_stall(kTick, waiting_agents, waiting_relays, live, [&](ProcessId p) -> std::optional<FollowerReport> {
      const auto it = of.find(p);
      if (it == of.end()) return std::nullopt;
      return it->second;
    });
  }
};

std::vector<ProcessId> who(const std::vector<StallBlame>& b) {
  std::vector<ProcessId> out;
  for (const auto& x : b) out.push_back(x.who);
  return out;
}

const ProcessId kAgent1{Role::Agent, 1}, kAgent2{Role::Agent, 2}, kAgent3{Role::Agent, 3}, kRelay1{Role::Relay, 1};

TEST(StallBlame, ASilentFollowerThatMissesNoSampleIsBlamedItself) {
  Reports r;
  r.of[kAgent3] = {kTick, 0};
  const auto b = r.blame(id_bit(3), 0);
  EXPECT_EQ(who(b), std::vector<ProcessId>{kAgent3});
  EXPECT_NE(b[0].reason.find("no answer"), std::string::npos);
}

TEST(StallBlame, NoHeartbeatReportBlamesTheSilentFollower) {
  EXPECT_EQ(who(Reports{}.blame(0, id_bit(1))), std::vector<ProcessId>{kRelay1});
}

// Agent 2 answered tick 92, so its consensus sample of tick 91 was written
// before; agents 1 and 3 (its neighbours) and relay 1 still wait for it.
TEST(StallBlame, TheSenderOfALostSampleIsBlamedNotItsWaitingReceivers) {
  Reports r;
  r.of[kAgent1] = {kTick, id_bit(2)};
  r.of[kAgent3] = {kTick, id_bit(2)};
  r.of[kRelay1] = {kTick, id_bit(2)};
  const auto b = r.blame(id_bit(1) | id_bit(3), id_bit(1));
  EXPECT_EQ(who(b), std::vector<ProcessId>{kAgent2});  // once, though three wait for it
  EXPECT_NE(b[0].reason.find("agent1 waits for"), std::string::npos) << b[0].reason;
}

TEST(StallBlame, AWaitOnASenderThatOwesItsAnswerTooIsJudgedByThatSendersReport) {
  Reports r;
  r.of[kAgent1] = {kTick, id_bit(3)};  // waits for agent 3, which has not answered...
  r.of[kAgent3] = {kTick, 0};          // ...and misses nothing: it is the silent one
  EXPECT_EQ(who(r.blame(id_bit(1) | id_bit(3), 0)), std::vector<ProcessId>{kAgent3});
}

TEST(StallBlame, AReportOfAnotherTickSaysNothingAboutThisOne) {
  Reports r;
  r.of[kAgent1] = {kTick - 1, id_bit(2)};  // never got this tick's clock: waits for the plant
  EXPECT_EQ(who(r.blame(id_bit(1), 0)), std::vector<ProcessId>{kAgent1});
  r.of[kAgent1] = {kTick + 1, 0};  // answered, and the answer was lost
  EXPECT_EQ(who(r.blame(id_bit(1), 0)), std::vector<ProcessId>{kAgent1});
}

TEST(StallBlame, ASenderOutOfTheRunIsNeverBlamed) {
  Reports r;
  r.of[kAgent1] = {kTick, id_bit(2)};
  EXPECT_EQ(who(r.blame(id_bit(1), 0, id_bit(1) | id_bit(3))), std::vector<ProcessId>{kAgent1});
}

TEST(StallBlame, WaitsInACycleFallBackToEveryoneWaiting) {
  Reports r;  // cannot happen in lockstep (a sample is due the tick after it is sent); still no empty answer
  r.of[kAgent1] = {kTick, id_bit(3)};
  r.of[kAgent3] = {kTick, id_bit(1)};
  EXPECT_EQ(who(r.blame(id_bit(1) | id_bit(3), 0)), (std::vector<ProcessId>{kAgent1, kAgent3}));
}

}  // namespace
}  // namespace nmg
