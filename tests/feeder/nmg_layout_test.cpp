// The default NMG layout against the feeder and the brief, and the checker's error reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "feeder_test_support.hpp"
#include "nmg/feeder/layout_check.hpp"
#include "nmg/feeder/nmg_network.hpp"

namespace nmg::feeder::test {
namespace {

bool mentions(const std::vector<std::string>& problems, const std::string& text) {
  return std::any_of(problems.begin(), problems.end(), [&](const std::string& p) { return p.find(text) != std::string::npos; });
}

std::string all(const std::vector<std::string>& problems) {
  std::string out;
  for (const std::string& p : problems) out += p + "\n";
  return out;
}

std::vector<std::string>& buses_of(NmgLayout& l, const std::string& mg) {
  return const_cast<Microgrid&>(l.microgrid(mg)).buses;
}

TEST(NmgLayout, DefaultLayoutFitsTheFeeder) {
  const std::vector<std::string> problems = layout_problems(ieee123_at_published_taps(), default_nmg_layout());
  EXPECT_TRUE(problems.empty()) << all(problems);
}

// BRIEF section 3 table: the load of each microgrid (kW, kvar), an independent record of the
// partition. The loads' total is 3490 kW / 1920 kvar.
TEST(NmgLayout, MicrogridLoadsMatchTheBriefTable) {
  const network::Network net = ieee123_at_published_taps();
  const NmgLayout layout = default_nmg_layout();
  const std::map<std::string, std::pair<double, double>> brief{
      {"mg1", {400, 200}}, {"mg2", {360, 180}}, {"mg3", {755, 470}}, {"mg4", {550, 300}},
      {"mg5", {360, 180}}, {"mg6", {745, 430}}, {"mg7", {320, 160}}};
  for (const Microgrid& mg : layout.microgrids) {
    double p_kw = 0.0, q_kvar = 0.0;
    for (const network::Load& l : net.loads)
      if (layout.microgrid_of_bus(l.bus) == &mg) {
        p_kw += l.p_w / 1e3;
        q_kvar += l.q_var / 1e3;
      }
    EXPECT_NEAR(p_kw, brief.at(mg.name).first, 1e-9) << mg.name;
    EXPECT_NEAR(q_kvar, brief.at(mg.name).second, 1e-9) << mg.name;
  }
}

TEST(NmgLayout, PccBusesAreThreePhaseBusesOfTheirMicrogrid) {
  const network::Network net = ieee123_at_published_taps();
  for (const Microgrid& mg : default_nmg_layout().microgrids) {
    const network::Bus* bus = net.find_bus(mg.pcc_bus);
    ASSERT_NE(bus, nullptr) << mg.name;
    EXPECT_EQ(bus->nodes, (std::vector<int>{1, 2, 3})) << mg.name;
  }
}

TEST(NmgLayout, ABusInTwoMicrogridsOrInNoneIsReported) {
  NmgLayout l = default_nmg_layout();
  buses_of(l, "mg2").push_back("7");
  std::erase(buses_of(l, "mg1"), "34");
  const std::vector<std::string> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "bus 7: in both microgrid mg1 and microgrid mg2")) << all(problems);
  EXPECT_TRUE(mentions(problems, "bus 34: in no microgrid")) << all(problems);
}

TEST(NmgLayout, UnknownBusIsReported) {
  NmgLayout l = default_nmg_layout();
  buses_of(l, "mg3").push_back("999");
  const std::vector<std::string> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "microgrid mg3: bus 999 is not in the feeder")) << all(problems);
}

TEST(NmgLayout, BreakerThatDoesNotJoinWhatItClaimsIsReported) {
  NmgLayout l = default_nmg_layout();
  for (InterMgBreaker& b : l.breakers) {
    if (b.name == "13-152") b.switch_line = "sw4";
    if (b.name == "97-197") b.mg_b = "mg6";
  }
  const std::vector<std::string> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "breaker 13-152: line.sw4 joins 60 and 160, not 13 and 152")) << all(problems);
  EXPECT_TRUE(mentions(problems, "breaker 97-197: bus 197 is in microgrid mg7, not in mg6")) << all(problems);
}

TEST(NmgLayout, MissingBreakerLeavesTwoMicrogridsJoined) {
  NmgLayout l = default_nmg_layout();
  std::erase_if(l.breakers, [](const InterMgBreaker& b) { return b.name == "13-18"; });
  const std::vector<std::string> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "line.l13: joins bus 13 (microgrid mg1) and bus 18 (microgrid mg2)")) << all(problems);
}

TEST(NmgLayout, MicrogridThatIsNotOneIslandIsReported) {
  NmgLayout l = default_nmg_layout();
  // Bus 52 moved to MG1: MG4 loses its head, and 52 is not connected to the rest of MG1.
  std::erase(buses_of(l, "mg4"), "52");
  buses_of(l, "mg1").push_back("52");
  const std::vector<std::string> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "microgrid mg1: not one island with the breakers open")) << all(problems);
  EXPECT_TRUE(mentions(problems, "microgrid mg4: not one island with the breakers open")) << all(problems);
}

TEST(NmgLayout, PccBusProblemsNameAnUnknownBusAndABusOfAnotherMicrogrid) {
  const network::Network net = ieee123_at_published_taps();
  Microgrid mg = default_nmg_layout().microgrid("mg2");
  EXPECT_TRUE(pcc_bus_problems(net, mg).empty()) << all(pcc_bus_problems(net, mg));
  mg.pcc_bus = "1055";
  EXPECT_EQ(pcc_bus_problems(net, mg), std::vector<std::string>{"PCC bus 1055 is not a bus of the feeder"});
  mg.pcc_bus = "8";  // three-phase, in mg1
  EXPECT_EQ(pcc_bus_problems(net, mg), std::vector<std::string>{"PCC bus 8 is not one of its buses"});
}

TEST(NmgLayout, SinglePhasePccBusIsReported) {
  NmgLayout l = default_nmg_layout();
  const_cast<Microgrid&>(l.microgrid("mg1")).pcc_bus = "3";
  const std::vector<std::string> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "microgrid mg1: PCC bus 3 has no phase 1")) << all(problems);
  EXPECT_THROW(build_nmg_network(ieee123_at_published_taps(), l), LayoutError);
}

TEST(NmgNetwork, EditsAddTheNewBreakersLandTheTiesAndAddOneSlotPerMicrogrid) {
  const NmgNetwork nmg = build_nmg_network(ieee123_at_published_taps(), default_nmg_layout());
  const network::Network& net = nmg.network;
  // New breakers in series with L13 and L73, at the 13 and 72 ends; their buses join MG2, MG6.
  network::Network copy = net;  // Network::find_line is non-const
  ASSERT_NE(copy.find_line("br13-18"), nullptr);
  EXPECT_EQ(copy.find_line("br13-18")->from.bus, "13");
  EXPECT_EQ(copy.find_line("l13")->from.bus, "br13-18");
  EXPECT_EQ(copy.find_line("l73")->from.bus, "br72-76");
  EXPECT_EQ(nmg.layout.microgrid_of_bus("br13-18")->name, "mg2");
  EXPECT_EQ(nmg.layout.microgrid_of_bus("br72-76")->name, "mg6");
  // Ties on their real buses, open; the dummy buses are gone.
  EXPECT_EQ(copy.find_line("sw7")->to.bus, "300");
  EXPECT_EQ(copy.find_line("sw8")->to.bus, "94");
  EXPECT_FALSE(copy.find_line("sw7")->closed);
  EXPECT_EQ(net.find_bus("300_open"), nullptr);
  // Every breaker and Sw1 open.
  for (const char* sw : {"sw1", "sw2", "sw3", "sw4", "sw5", "br13-18", "br72-76"}) EXPECT_FALSE(copy.find_line(sw)->closed) << sw;
  EXPECT_TRUE(copy.find_line("sw6")->closed);
  // One slot per microgrid: 480 V bus, transformer and stub source, and the grid source.
  EXPECT_EQ(net.sources.size(), 1u + 7u);
  EXPECT_EQ(net.transformers.size(), 8u + 7u);
  EXPECT_EQ(nmg.layout.microgrid_of_bus("ibr_mg5")->name, "mg5");
  // The edited network still satisfies every claim of the layout except the ones about the
  // edits themselves: every bus in exactly one microgrid (or the substation).
  std::size_t assigned = nmg.layout.substation_buses.size();
  for (const Microgrid& mg : nmg.layout.microgrids) assigned += mg.buses.size();
  EXPECT_EQ(assigned, net.buses.size());
}

}  // namespace
}  // namespace nmg::feeder::test
