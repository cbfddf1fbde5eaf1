// The plant core under scheduled faults: who is in each tick's clock, what the
// lost-agent policy does to the breakers (Fig. 4's reset end to end), and
// when a delayed command lands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include "nmg/sim/plant_core.h"
#include "nmg/sim/standin.h"

namespace nmg::sim {
namespace {

// Remembers what the core did to it; the physics does not matter here.
class RecordingModel : public PlantModel {
 public:
  std::map<std::uint16_t, bool>* breakers;
  std::map<std::uint16_t, double>* omega;
  RecordingModel(std::map<std::uint16_t, bool>* b, std::map<std::uint16_t, double>* w) : breakers(b), omega(w) {}
  void set_breaker(std::uint16_t id, bool closed) override { (*breakers)[id] = closed; }
  void apply_command(const CommandData& c) override { (*omega)[c.ibr_id] = c.omega_rad_s; }
  void advance(SimTimeNs, SimTimeNs) override {}
  MeasurementData measure(std::uint16_t id) const override { return {id, 0, 0, 0, 0, 0}; }
  std::vector<std::string> record_columns() const override { return {}; }
  void record_values(std::vector<double>&) const override {}
};

// What every agent commands at tick k (within plant.command_limits' band).
double omega_sent_at(Tick k) { return kNominalOmega + 0.01 * static_cast<double>(k); }

// Three MGs in a row, one IBR each: breaker 1 joins MG1-MG2, breaker 2 MG2-MG3.
Scenario three_mgs() {
  Scenario s;
  s.time.control_period_ns = 10'000'000;
  s.time.duration_ns = 1'000'000'000;
  for (std::uint16_t i = 1; i <= 3; ++i) {
    s.microgrids.push_back({i, "MG" + std::to_string(i)});
    s.ibrs.push_back({i, "", i, "", 1e6, std::nullopt, std::nullopt});
  }
  s.breakers = {{1, "b1", 1, 2, false}, {2, "b2", 2, 3, false}};
  return s;
}

struct Plant {
  Scenario s;
  Wiring w;
  std::map<std::uint16_t, bool> breakers;
  std::map<std::uint16_t, double> omega;
  std::vector<std::string> events;
  PlantCore core;
  explicit Plant(Scenario scenario)
      : s(std::move(scenario)), w(make_wiring(s)),
        core(s, w, std::make_unique<RecordingModel>(&breakers, &omega),
             [this](Tick k, const std::string& kind, const std::string& d) {
               events.push_back(std::to_string(k) + " " + kind + " " + d);
             },
             ClosingLimits{0.02, 2.0, 2.5}) {}

  // Every live process answers: agents command omega_sent_at(tick); relays
  // close, or answer as `relay_close` says for their breaker.
  std::function<bool(std::uint16_t breaker)> relay_close = [](std::uint16_t) { return true; };
  std::function<bool(std::uint16_t breaker)> relay_trip = [](std::uint16_t) { return false; };
  void answer_all() {
    const Tick k = core.tick();
    for (auto id : s.ibr_ids()) {
      if (mask_has(core.clock().live_agents, id)) {
        core.on_command(k, {id, omega_sent_at(k), kNominalVPeak, 0}, core.clock().version);
      }
    }
    for (auto id : s.breaker_ids()) {
      if (mask_has(core.clock().live_relays, id)) {
        core.on_breaker_command(k, id, relay_close(id), relay_trip(id), core.clock().version);
      }
    }
    ASSERT_TRUE(core.tick_complete()) << "tick " << k;
    core.advance();
  }
  void run_to(Tick k) {
    while (core.tick() < k) answer_all();
  }
  bool logged(const std::string& event) const {
    return std::find(events.begin(), events.end(), event) != events.end();
  }
};

// A relay that follows Fig. 4's reset: it answers open while the clock says
// the plant opened its breaker, and otherwise closes.
bool resetting_relay(const PlantCore& core, std::uint16_t breaker) {
  return !mask_has(core.clock().breakers_reset, breaker);
}

const ProcessId kAgent2{Role::Agent, 2};

TEST(PlantCoreFaults, AScheduledKillLeavesTheClockAtItsTickAndTheBarrierStopsWaiting) {
  Scenario s = three_mgs();
  s.faults.processes = FaultSchedule({{ProcessFaultKind::Kill, kAgent2, 5, 0}});
  Plant p(std::move(s));
  p.run_to(4);
  EXPECT_TRUE(mask_has(p.core.clock().live_agents, 2));
  p.run_to(5);
  EXPECT_FALSE(mask_has(p.core.clock().live_agents, 2));
  EXPECT_FALSE(mask_has(p.core.barrier().waiting_agents(), 2));
  p.run_to(50);  // never waits for it again
  EXPECT_FALSE(mask_has(p.core.clock().live_agents, 2));
  EXPECT_EQ(p.omega[2], omega_sent_at(4));  // hold_references: the last command it sent
  EXPECT_NE(std::find(p.events.begin(), p.events.end(), "5 process_dropped agent2: scheduled kill"), p.events.end());
}

TEST(PlantCoreFaults, APausedAgentIsBackAtItsResumeTickAndMarkedJoined) {
  Scenario s = three_mgs();
  s.faults.processes = FaultSchedule({{ProcessFaultKind::Pause, kAgent2, 3, 6}});
  Plant p(std::move(s));
  p.run_to(3);
  EXPECT_FALSE(mask_has(p.core.clock().live_agents, 2));
  p.run_to(5);
  EXPECT_FALSE(mask_has(p.core.clock().live_agents, 2));
  p.run_to(6);
  EXPECT_TRUE(mask_has(p.core.clock().live_agents, 2));
  EXPECT_TRUE(mask_has(p.core.joined_agents(), 2));
  EXPECT_TRUE(mask_has(p.core.barrier().waiting_agents(), 2));  // it owes tick 6 again
  p.run_to(7);
  EXPECT_EQ(p.core.joined_agents(), 0u);
}

Scenario trip_and_restart_agent3(Tick kill, Tick restart) {
  Scenario s = three_mgs();
  s.policies.lost_agent = LostAgentPolicy::TripBreakers;
  s.faults.processes = FaultSchedule({{ProcessFaultKind::Kill, {Role::Agent, 3}, kill, 0},
                                      {ProcessFaultKind::Restart, {Role::Agent, 3}, restart, 0}});
  return s;
}

TEST(PlantCoreFaults, TripBreakersOpensTheLostAgentsMicrogridAndTellsItsRelay) {
  Plant p(trip_and_restart_agent3(10, 20));
  p.run_to(9);
  EXPECT_EQ(p.core.clock().breakers_reset, 0u);
  p.run_to(10);  // agent 3 is dropped as tick 10 opens: its clock already asks relay 2 to reset
  EXPECT_EQ(p.core.clock().breakers_reset, id_bit(2));
  EXPECT_TRUE(p.breakers[1] && p.breakers[2]);  // closed by the relays at tick 0; opens at tick 10's advance
  p.run_to(11);
  EXPECT_TRUE(p.breakers[1]);   // MG1-MG2: not MG3's
  EXPECT_FALSE(p.breakers[2]);  // MG2-MG3: tripped
  EXPECT_TRUE(p.logged("10 breaker_tripped breaker 2: lost-agent policy"));
}

// A relay's protection trip opens its breaker at that tick's advance, as a trip
// with its cause, and resets it as any plant opening does: the clock asks the
// relay to answer open, and a close it sends before that does not count.
TEST(PlantCoreFaults, AProtectionTripOpensTheBreakerAndNeedsAFreshClose) {
  Plant p(three_mgs());
  p.run_to(5);
  ASSERT_TRUE(p.breakers[2]);
  p.relay_trip = [&](std::uint16_t b) { return b == 2 && p.core.tick() == 5; };
  p.relay_close = [&](std::uint16_t b) { return b != 2 || p.core.tick() != 5; };  // open with the trip, then close
  p.run_to(6);
  EXPECT_FALSE(p.breakers[2]);
  EXPECT_TRUE(p.breakers[1]);
  EXPECT_TRUE(p.logged("5 breaker_tripped breaker 2: protection (relay 2)"));
  EXPECT_EQ(p.core.clock().breakers_reset, id_bit(2));
  p.run_to(10);  // the relay keeps asking to close without answering open: refused
  EXPECT_FALSE(p.breakers[2]);
  EXPECT_TRUE(p.logged("6 close_refused breaker 2: opened by the plant, its relay has not reset since"));
  p.relay_close = [&](std::uint16_t b) { return resetting_relay(p.core, b); };
  p.run_to(13);  // answers open at tick 10 (reset seen), closes afresh at 11
  EXPECT_TRUE(p.breakers[2]);
  EXPECT_EQ(p.core.clock().breakers_reset, 0u);
}

// The bug of issue 12: the relay's latch, never reset, kept asking to close,
// and the plant closed the breaker the tick the agent was back, with no sync.
TEST(PlantCoreFaults, ALatchedCloseFromBeforeATripNeverClosesTheBreakerAgain) {
  Plant p(trip_and_restart_agent3(10, 20));
  p.run_to(40);  // relay 2 never stops asking to close
  EXPECT_FALSE(p.breakers[2]);
  EXPECT_TRUE(mask_has(p.core.clock().breakers_reset, 2));
  EXPECT_TRUE(p.logged("10 close_refused breaker 2: opened by the plant, its relay has not reset since"));
}

TEST(PlantCoreFaults, AfterATripOnlyACloseSentAfterTheRelaysResetCounts) {
  Plant p(trip_and_restart_agent3(10, 20));
  p.relay_close = [&p](std::uint16_t b) { return resetting_relay(p.core, b); };
  p.run_to(11);
  EXPECT_EQ(p.core.clock().breakers_reset, 0u);  // relay 2 answered open at tick 10
  p.run_to(20);
  EXPECT_FALSE(p.breakers[2]);  // held open while agent 3 is away, though relay 2 closes again
  // Agent 3 is back at tick 20: the hold ends with a fresh reset, so a close
  // relay 2 latched while the agent was away does not count either.
  EXPECT_TRUE(mask_has(p.core.clock().breakers_reset, 2));
  p.run_to(21);
  EXPECT_FALSE(p.breakers[2]);
  p.run_to(23);  // answered open at 20 (the first clock that asked), closed at 21
  EXPECT_TRUE(p.breakers[2]);
}

TEST(PlantCoreFaults, ARelayThatDiesWhileItsBreakerIsOpenLeavesItOpen) {
  Scenario s = trip_and_restart_agent3(10, 20);
  s.faults.processes = FaultSchedule({{ProcessFaultKind::Kill, {Role::Agent, 3}, 10, 0},
                                      {ProcessFaultKind::Restart, {Role::Agent, 3}, 20, 0},
                                      {ProcessFaultKind::Kill, {Role::Relay, 2}, 15, 0}});
  Plant p(std::move(s));
  p.relay_close = [&p](std::uint16_t b) { return resetting_relay(p.core, b); };
  p.run_to(60);
  EXPECT_FALSE(mask_has(p.core.clock().live_relays, 2));
  EXPECT_FALSE(p.breakers[2]);
  EXPECT_TRUE(p.breakers[1]);
}

TEST(PlantCoreCommands, ACommandNoControllerSendsNeverReachesTheInverter) {
  Plant p(three_mgs());
  p.run_to(3);
  ASSERT_EQ(p.omega[1], omega_sent_at(2));
  const Tick k = p.core.tick();
  // The forged command of issue 20: omega = 400 rad/s, 6.1 % over nominal (band 5 %).
  p.core.on_command(k, {1, 400.0, kNominalVPeak, 0});
  p.core.on_command(k, {2, std::nan(""), kNominalVPeak, 0});
  p.core.on_command(k, {3, kNominalOmega, 1.6 * kNominalVPeak, 0});
  EXPECT_EQ(p.core.barrier().waiting_agents(), 0u);  // refused, but answered: the tick goes on
  for (auto id : p.s.breaker_ids()) p.core.on_breaker_command(k, id, true, false);
  p.core.advance();  // answers act here
  for (std::uint16_t ibr : {1, 2, 3}) EXPECT_EQ(p.omega[ibr], omega_sent_at(2)) << ibr;  // all hold their last
  EXPECT_TRUE(p.logged("3 command_refused IBR 1: omega 400 rad/s is 6.1 % off nominal (limit 5 %)"));
  EXPECT_EQ(std::count_if(p.events.begin(), p.events.end(),
                          [](const std::string& e) { return e.rfind("3 command_refused IBR ", 0) == 0; }),
            3);
  // 4.9 % off is still a command: the band is not a tuning limit.
  p.core.on_command(p.core.tick(), {1, 1.049 * kNominalOmega, kNominalVPeak, 0});
  p.core.advance();
  EXPECT_DOUBLE_EQ(p.omega[1], 1.049 * kNominalOmega);
}

TEST(PlantCoreClosings, EveryClosingIsRecordedWithItsClusterEvenWithoutFigures) {
  Plant p(three_mgs());
  p.run_to(2);
  const std::vector<ClosingRecord> records = p.core.take_closing_records();
  ASSERT_EQ(records.size(), 2u);  // both breakers closed at tick 0
  for (const ClosingRecord& r : records) {
    EXPECT_EQ(r.tick, 0);
    EXPECT_DOUBLE_EQ(r.cluster_rating_va, 3e6);  // all three MGs, 1 MVA each
    EXPECT_TRUE(std::isnan(r.measured.slip_hz));  // this model measures nothing
    EXPECT_FALSE(r.flagged());                     // and nothing unmeasured fails
  }
  EXPECT_TRUE(p.core.take_closing_records().empty());
}

TEST(PlantCoreFaults, ADelayedAgentsCommandsLandTheirDelayLateAndNeverRollBack) {
  Scenario s = three_mgs();
  // Commands sent in [50 ms, 80 ms) (ticks 5, 6, 7) land 25 ms = 3 ticks late.
  s.faults.command_delays.push_back({2, {50'000'000, 80'000'000}, 25'000'000});
  Plant p(std::move(s));
  p.run_to(5);
  EXPECT_EQ(p.omega[2], omega_sent_at(4));
  p.run_to(6);
  EXPECT_EQ(p.omega[2], omega_sent_at(4));  // tick 5's command is held back
  p.run_to(8);
  EXPECT_EQ(p.omega[2], omega_sent_at(4));
  EXPECT_EQ(p.omega[1], omega_sent_at(7));  // the others are not delayed
  // Tick 8: its own command (not delayed) and tick 5's (due at 8) compete; the newest wins.
  p.run_to(9);
  EXPECT_EQ(p.omega[2], omega_sent_at(8));
  p.run_to(12);
  EXPECT_EQ(p.omega[2], omega_sent_at(11));  // ticks 6 and 7, due at 9 and 10, were older: dropped
}

TEST(PlantCoreFaults, ARejoinRequestIsGrantedAtTheNextTickUnlessTheScheduleKeepsItOut) {
  Scenario s = three_mgs();
  s.faults.processes = FaultSchedule({{ProcessFaultKind::Kill, {Role::Relay, 1}, 2, 0}});
  Plant p(std::move(s));
  p.run_to(3);
  p.core.drop(kAgent2, "DDS liveliness lost");
  p.core.request_rejoin(kAgent2);
  p.core.request_rejoin({Role::Relay, 1});
  EXPECT_FALSE(mask_has(p.core.clock().live_agents, 2));
  p.answer_all();
  EXPECT_TRUE(mask_has(p.core.clock().live_agents, 2));
  EXPECT_FALSE(mask_has(p.core.clock().live_relays, 1));  // killed by the schedule: stays out
}

// A drop the plant decides while tick 5 is open (lease, stall) reopens the
// tick: the run goes on exactly as with agent 2 killed by the schedule at 5,
// the lost-agent policy's resets in tick 5's clock included. Answers of the
// first version are discarded, also agent 2's own.
// Three MGs under the trip-breakers policy, with agent 2 killed by the schedule at `tick`, or
// (none) not: the run in which the plant drops it mid-tick instead.
Scenario trip_breakers_killing_agent2_at(std::optional<Tick> tick) {
  Scenario s = three_mgs();
  s.policies.lost_agent = LostAgentPolicy::TripBreakers;
  if (tick) s.faults.processes = FaultSchedule({{ProcessFaultKind::Kill, kAgent2, *tick, 0}});
  return s;
}

TEST(PlantCoreFaults, ADropMidTickReopensTheTickAsIfTheScheduleHadTakenTheProcessOutThere) {
  Plant scheduled(trip_breakers_killing_agent2_at(5)), dropped(trip_breakers_killing_agent2_at(std::nullopt));
  scheduled.run_to(5);
  dropped.run_to(5);
  const Tick k = 5;
  dropped.core.on_command(k, {2, 999.0, kNominalVPeak, 0});  // agent 2 answered before it was lost
  dropped.core.on_command(k, {1, 998.0, kNominalVPeak, 0});
  dropped.core.on_breaker_command(k, 1, true, false);
  EXPECT_TRUE(dropped.core.drop(kAgent2, "DDS liveliness lost"));
  EXPECT_FALSE(dropped.core.drop(kAgent2, "DDS liveliness lost"));  // once
  EXPECT_EQ(dropped.core.clock().version, 1u);
  EXPECT_EQ(dropped.core.barrier().waiting_agents(), id_bit(1) | id_bit(3));  // all live answer again
  EXPECT_EQ(dropped.core.barrier().waiting_relays(), id_bit(1) | id_bit(2));
  dropped.core.on_command(k, {3, 997.0, kNominalVPeak, 0});  // computed at version 0: ignored
  EXPECT_TRUE(mask_has(dropped.core.barrier().waiting_agents(), 3));
  for (Tick t = 5; t < 20; ++t) {
    const ClockData& a = scheduled.core.clock();
    const ClockData& b = dropped.core.clock();
    ASSERT_EQ(a.tick, b.tick);
    EXPECT_EQ(a.live_agents, b.live_agents) << t;
    EXPECT_EQ(a.live_relays, b.live_relays) << t;
    EXPECT_EQ(a.breakers_closed, b.breakers_closed) << t;
    EXPECT_EQ(a.breakers_reset, b.breakers_reset) << t;
    EXPECT_EQ(scheduled.omega, dropped.omega) << t;
    EXPECT_EQ(scheduled.breakers, dropped.breakers) << t;
    scheduled.answer_all();
    dropped.answer_all();
    EXPECT_EQ(dropped.core.clock().version, 0u);  // a new tick starts at version 0
  }
  EXPECT_NE(dropped.core.clock().breakers_reset, 0u);  // the policy acted: the comparison saw it
}

// A reset asked for before the drop (relay 2's protection trip answered at tick 4) starts at
// tick 5 in the reopened tick as in the scheduled one, so the relay's open answer at tick 5
// clears it in both runs alike.
TEST(PlantCoreFaults, AReopenedTickKeepsAnEarlierResetWhereTheScheduledDropHasIt) {
  Plant scheduled(trip_breakers_killing_agent2_at(5)), dropped(trip_breakers_killing_agent2_at(std::nullopt));
  for (Plant* p : {&scheduled, &dropped}) {
    p->relay_trip = [p](std::uint16_t b) { return b == 2 && p->core.tick() == 4; };
    p->relay_close = [p](std::uint16_t b) { return resetting_relay(p->core, b); };
    p->run_to(5);
  }
  ASSERT_TRUE(dropped.core.drop(kAgent2, "DDS liveliness lost"));
  bool reset_seen = false;
  for (Tick t = 5; t < 12; ++t) {
    EXPECT_EQ(scheduled.core.clock().breakers_reset, dropped.core.clock().breakers_reset) << t;
    EXPECT_EQ(scheduled.breakers, dropped.breakers) << t;
    reset_seen |= mask_has(dropped.core.clock().breakers_reset, 2);
    scheduled.answer_all();
    dropped.answer_all();
  }
  EXPECT_TRUE(reset_seen);
}

}  // namespace
}  // namespace nmg::sim
