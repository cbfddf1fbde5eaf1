// The faults and policies sections: what each fault becomes, and errors that
// name the fault and the field.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>

#include "nmg/core/input_error.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg/scenario/wiring.h"

namespace nmg {
namespace {

const std::string kBase = NMG_SOURCE_DIR "/configs/standin_7mg.yaml";

Scenario with_faults(const std::string& name, const std::string& yaml) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).string();
  std::ofstream(path) << "extends: " << kBase << "\n" << yaml << "\n";
  return load_scenario(path);
}

TEST(FaultLoader, ProcessFaultsBecomeTicksOfTheSchedule) {
  const Scenario s = with_faults("f_proc.yaml",
                                 "faults:\n"
                                 "  - {kill: agent3, at_s: 2.0}\n"
                                 "  - {restart: agent3, at_s: 3.0}\n"
                                 "  - {pause: relay2, at_s: 1.0, until_s: 1.5}\n"
                                 "policies: {lost_agent: trip_breakers}\n");
  const ControlClock c = s.clock();
  const ProcessId agent3{Role::Agent, 3}, relay2{Role::Relay, 2};
  EXPECT_FALSE(s.faults.processes.out_at(agent3, c.first_tick_at_or_after(2'000'000'000) - 1));
  EXPECT_TRUE(s.faults.processes.out_at(agent3, c.first_tick_at_or_after(2'000'000'000)));
  EXPECT_FALSE(s.faults.processes.out_at(agent3, c.first_tick_at_or_after(3'000'000'000)));
  EXPECT_TRUE(s.faults.processes.out_at(relay2, c.first_tick_at_or_after(1'200'000'000)));
  EXPECT_EQ(s.policies.lost_agent, LostAgentPolicy::TripBreakers);
}

TEST(FaultLoader, LinkFaultsChangeOnlyTheirLinksInsideTheirWindow) {
  const Scenario s = with_faults("f_link.yaml",
                                 "faults:\n"
                                 "  - {link: {from: 1, to: 2}, at_s: 1.0, until_s: 2.0, latency_ms: 100}\n"
                                 "  - {cut: {between: [2, 3]}, at_s: 1.0, until_s: 2.0}\n"
                                 "  - {delay: agent4, at_s: 1.0, until_s: 2.0, delay_ms: 50}\n");
  const LinkModel m = make_link_model(s);
  const ControlClock c = s.clock();
  const Tick inside = c.first_tick_at_or_after(1'500'000'000), before = c.first_tick_at_or_after(500'000'000);
  const ProcessId a1{Role::Agent, 1}, a2{Role::Agent, 2}, a3{Role::Agent, 3}, a4{Role::Agent, 4};
  EXPECT_EQ(m.decide(Stream::Consensus, a1, a2, inside).due_tick, inside + ceil_div(100'000'000, c.period_ns));
  EXPECT_EQ(m.decide(Stream::Consensus, a1, a2, before).due_tick, before + 1);
  EXPECT_EQ(m.decide(Stream::Consensus, a2, a1, inside).due_tick, inside + 1);  // one direction only
  EXPECT_FALSE(m.decide(Stream::Sync, a2, a3, inside).delivered);
  EXPECT_FALSE(m.decide(Stream::Sync, a3, a2, inside).delivered);
  EXPECT_TRUE(m.decide(Stream::Sync, a3, a2, before).delivered);
  for (auto j : make_wiring(s).comm_neighbours(4)) {
    EXPECT_EQ(m.decide(Stream::Consensus, a4, {Role::Agent, j}, inside).due_tick,
              inside + ceil_div(50'000'000, c.period_ns));
  }
  ASSERT_EQ(s.faults.command_delays.size(), 1u);
  EXPECT_EQ(s.faults.command_delays[0].delay_ns, 50'000'000);
}

TEST(FaultLoader, ShortsKeepTheirBusPhasesResistancesAndWindow) {
  const Scenario s = with_faults("f_short.yaml",
                                 "faults:\n"
                                 "  - {short: {bus: \"60\", phases: abg, r_ohm: 0.01, r_ground_ohm: 0.1}, at_s: 1.0, "
                                 "until_s: 1.1}\n"
                                 "  - {short: {bus: \"L7\", phases: bc}, at_s: 1.5}\n");
  ASSERT_EQ(s.faults.shorts.size(), 2u);
  const ShortCircuitConfig& dlg = s.faults.shorts[0];
  EXPECT_EQ(dlg.bus, "60");
  EXPECT_EQ(dlg.phases, (std::array<bool, 3>{true, true, false}));
  EXPECT_TRUE(dlg.grounded);
  EXPECT_EQ(dlg.r_ohm, 0.01);
  EXPECT_EQ(dlg.r_ground_ohm, 0.1);
  EXPECT_EQ(dlg.window.start_ns, 1'000'000'000);
  EXPECT_EQ(dlg.window.end_ns, 1'100'000'000);
  const ShortCircuitConfig& ll = s.faults.shorts[1];
  EXPECT_EQ(ll.fault_index, 1u);
  EXPECT_EQ(ll.bus, "l7");  // the feeder's names are lower case
  EXPECT_EQ(ll.phases, (std::array<bool, 3>{false, true, true}));
  EXPECT_FALSE(ll.grounded);
  EXPECT_EQ(ll.r_ohm, 0.0);  // bolted
  EXPECT_EQ(ll.window.end_ns, s.time.duration_ns);  // no until_s: only a breaker clears it
}

TEST(FaultLoader, FalsifyFaultsBecomeAttacksOfTheirAgentWithKindFieldWindowAndValue) {
  const Scenario s = with_faults("f_attack.yaml",
                                 "faults:\n"
                                 "  - {falsify: agent4, at_s: 2, until_s: 3, field: omega_secondary, offset: 0.5}\n"
                                 "  - {falsify: agent4, at_s: 3, until_s: 4, field: q_ratio, scale: -2}\n"
                                 "  - {falsify: agent2, at_s: 3, until_s: 5, replay_from_s: 0.5}\n"
                                 "  - {falsify: agent3, at_s: 1, until_s: 2, field: theta, freeze: true}\n");
  using control::AttackKind, control::ConsensusField;
  ASSERT_EQ(s.faults.attacks.size(), 4u);
  const auto& a = s.faults.attacks;
  EXPECT_EQ(a[0].ibr_id, 4);
  EXPECT_EQ(a[0].kind, AttackKind::offset);
  EXPECT_EQ(a[0].field, ConsensusField::omega_secondary);
  EXPECT_EQ(a[0].value, 0.5);
  EXPECT_EQ(a[0].at_ns, 2'000'000'000);
  EXPECT_EQ(a[0].until_ns, 3'000'000'000);
  EXPECT_EQ(a[1].kind, AttackKind::scale);
  EXPECT_EQ(a[1].value, -2.0);  // back to back with the first: [2, 3) and [3, 4) do not overlap
  EXPECT_EQ(a[2].kind, AttackKind::replay);
  EXPECT_EQ(a[2].field, ConsensusField::all);  // replay and freeze play the whole sample by default
  EXPECT_EQ(a[2].replay_from_ns, 500'000'000);
  EXPECT_EQ(a[3].kind, AttackKind::freeze);
  EXPECT_EQ(a[3].field, ConsensusField::theta);
  EXPECT_TRUE(s.faults.links.empty());  // an attack changes the samples, not the links
}

void expect_error(const std::string& name, const std::string& yaml, const std::string& field,
                  const std::string& problem) {
  try {
    with_faults(name, yaml);
    ADD_FAILURE() << "no error for " << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  }
}

TEST(FaultLoader, BadFaultsNameTheFaultTheFieldAndTheProblem) {
  expect_error("e1.yaml", "faults: [{kill: agent9, at_s: 1}]", "faults[0].kill", "not a process");
  expect_error("e2.yaml", "faults: [{kill: agent1}]", "faults[0].at_s", "required");
  expect_error("e3.yaml", "faults: [{kill: agent1, pause: agent2, at_s: 1}]", "faults[0]", "exactly one");
  expect_error("e4.yaml", "faults: [{pause: agent1, at_s: 2, until_s: 1}]", "faults[0].until_s", "after at_s");
  expect_error("e5.yaml", "faults: [{restart: agent1, at_s: 2}]", "faults", "earlier kill");
  expect_error("e6.yaml", "faults: [{kill: agent1, at_s: 99}]", "faults[0].at_s", "end of the run");
  expect_error("e7.yaml", "faults: [{cut: {from: 1, to: 5}, at_s: 1, until_s: 2}]", "faults[0].cut.to",
               "not communication neighbours");
  expect_error("e8.yaml", "faults: [{link: {from: 1, to: 2}, at_s: 1, until_s: 2}]", "faults[0]", "loss or latency_ms");
  expect_error("e9.yaml", "faults: [{kill: agent1, at_s: 1, delay_ms: 5}]", "faults[0].delay_ms", "not used");
  expect_error("e10.yaml", "policies: {lost_agent: explode}", "policies.lost_agent", "hold_references");
  expect_error("e11.yaml", "faults: [{restart: relay1, at_s: 2}]", "faults[0].restart", "only agents");
  expect_error("e12.yaml", "faults: [{short: {bus: '1', phases: a}, at_s: 1}]", "faults[0].short.phases", "add g");
  expect_error("e13.yaml", "faults: [{short: {bus: '1', phases: abd}, at_s: 1}]", "faults[0].short.phases",
               "phase letters");
  expect_error("e14.yaml", "faults: [{short: {bus: '1', phases: ag, r_ohm: -0.1}, at_s: 1}]",
               "faults[0].short.r_ohm", "between 0");
  expect_error("e15.yaml", "faults: [{short: {bus: '1', phases: ab, r_ground_ohm: 1}, at_s: 1}]",
               "faults[0].short.r_ground_ohm", "without g");
  expect_error("e16.yaml",
               "faults: [{short: {bus: '1', phases: ag}, at_s: 1, until_s: 2}, {short: {bus: '1', phases: bg}, "
               "at_s: 1.5, until_s: 3}]",
               "faults[1].at_s", "overlaps the short at bus 1 of faults[0]");
  expect_error("e17.yaml", "faults: [{short: {phases: ag}, at_s: 1}]", "faults[0].short.bus", "required");
  expect_error("e17w.yaml", "faults: [{kill: agent1, at_s: 1, wire: false}]", "faults[0].wire", "link or cut");
  expect_error("e18.yaml", "faults: [{short: {bus: '1', phases: ag}, at_s: 1, loss: 0.5}]", "faults[0].loss",
               "not used");
}

TEST(FaultLoader, BadFalsifyFaultsNameTheFieldAndTheProblem) {
  const auto bad = [](const std::string& name, const std::string& fault, const std::string& field,
                      const std::string& problem) { expect_error(name, "faults: [" + fault + "]", field, problem); };
  bad("a1.yaml", "{falsify: agent9, at_s: 1, until_s: 2, field: q_ratio, offset: 1}", "faults[0].falsify",
      "not a process");
  bad("a2.yaml", "{falsify: relay1, at_s: 1, until_s: 2, field: q_ratio, offset: 1}", "faults[0].falsify",
      "only an agent");
  bad("a3.yaml", "{falsify: agent1, at_s: 1, until_s: 2, field: omega_secondary_rad_s, offset: 1}",
      "faults[0].field", "not a consensus field (omega_secondary, q_ratio");
  bad("a4.yaml", "{falsify: agent1, at_s: 2, until_s: 2, field: q_ratio, offset: 1}", "faults[0].until_s",
      "after at_s");
  bad("a5.yaml", "{falsify: agent1, at_s: 1, field: q_ratio, offset: 1}", "faults[0].until_s", "required");
  bad("a6.yaml", "{falsify: agent1, at_s: 1, until_s: 2, offset: 1}", "faults[0].field", "required");
  bad("a7.yaml", "{falsify: agent1, at_s: 1, until_s: 2, field: q_ratio}", "faults[0]", "exactly one of offset");
  bad("a8.yaml", "{falsify: agent1, at_s: 1, until_s: 2, field: q_ratio, offset: 1, scale: 2}", "faults[0]",
      "exactly one of offset");
  bad("a9.yaml", "{falsify: agent1, at_s: 1, until_s: 2, field: all, scale: 2}", "faults[0].field",
      "'all' needs replay_from_s or freeze");
  bad("a10.yaml", "{falsify: agent1, at_s: 1, until_s: 2, replay_from_s: 1}", "faults[0].replay_from_s",
      "before at_s");
  bad("a11.yaml", "{falsify: agent1, at_s: 1, until_s: 2, freeze: false}", "faults[0].freeze", "freeze: true");
  bad("a12.yaml", "{falsify: agent1, at_s: 1, until_s: 2, field: q_ratio, offset: .nan}", "faults[0].offset",
      "must be a number");
  bad("a13.yaml", "{falsify: agent1, at_s: 1, until_s: 2, field: q_ratio, offset: 1, loss: 0.5}", "faults[0].loss",
      "not used");
  bad("a14.yaml", "{kill: agent1, at_s: 1, offset: 0.5}", "faults[0].offset", "not used");
  expect_error("a15.yaml",
               "faults: [{falsify: agent1, at_s: 1, until_s: 3, freeze: true}, "
               "{falsify: agent1, at_s: 2, until_s: 4, field: q_ratio, offset: 1}]",
               "faults[1].at_s", "overlaps another falsify of agent1");
}

}  // namespace
}  // namespace nmg
