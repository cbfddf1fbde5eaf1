// The layout file configs/ieee123/nmg7_layout.yaml against the feeder and the brief, and the
// checker's error reports, each at its field of the layout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "feeder_test_support.hpp"
#include "nmg/feeder/layout_check.hpp"
#include "nmg/feeder/nmg_network.hpp"

namespace nmg::feeder::test {
namespace {

bool mentions(const std::vector<LayoutProblem>& problems, const std::string& text, const std::string& field = "") {
  return std::any_of(problems.begin(), problems.end(), [&](const LayoutProblem& p) {
    return p.text.find(text) != std::string::npos && (field.empty() || p.field == field);
  });
}

std::string all(const std::vector<LayoutProblem>& problems) {
  std::string out;
  for (const LayoutProblem& p : problems) out += p.field + ": " + p.text + "\n";
  return out;
}

std::string all(const std::vector<std::string>& problems) {
  std::string out;
  for (const std::string& p : problems) out += p + "\n";
  return out;
}

std::vector<std::string>& buses_of(NmgLayout& l, const std::string& mg) {
  return const_cast<Microgrid&>(l.microgrid(mg)).buses;
}

TEST(NmgLayout, TheLayoutFileFitsTheFeeder) {
  const std::vector<LayoutProblem> problems = layout_problems(ieee123_at_published_taps(), ieee123_nmg7_layout());
  EXPECT_TRUE(problems.empty()) << all(problems);
}

// The partition as docs/feeder.md publishes it (BRIEF section 3): the buses of each
// microgrid, its inverter (PCC) bus and the breakers, in the topics' order, all open.
TEST(NmgLayout, TheLayoutFileHoldsThePublishedPartition) {
  const NmgLayout l = ieee123_nmg7_layout();
  auto range = [](int first, int last, std::vector<std::string> extra) {
    std::vector<std::string> out;
    for (int b = first; b <= last; ++b) out.push_back(std::to_string(b));
    out.insert(out.end(), extra.begin(), extra.end());
    return out;
  };
  std::vector<std::string> mg5 = range(67, 75, {"160", "160r", "450"});
  for (const std::string& b : range(97, 100, {})) mg5.push_back(b);
  const std::vector<std::pair<std::vector<std::string>, std::string>> published{
      {range(1, 17, {"149", "9r", "34"}), "8"},   {range(18, 33, {"25r", "250"}), "25"},
      {range(35, 51, {"135", "151"}), "47"},      {range(52, 66, {"152", "61s", "610"}), "64"},
      {mg5, "67"},                                {range(76, 96, {}), "76"},
      {range(101, 114, {"197", "300"}), "105"}};
  ASSERT_EQ(l.microgrids.size(), published.size());
  for (std::size_t k = 0; k < published.size(); ++k) {
    const Microgrid& mg = l.microgrids[k];
    EXPECT_EQ(mg.name, "mg" + std::to_string(k + 1));
    EXPECT_EQ(mg.buses, published[k].first) << mg.name;
    EXPECT_EQ(mg.pcc_bus, published[k].second) << mg.name;
    EXPECT_EQ(mg.rating_kva, 1000.0) << mg.name;  // BRIEF: 1 MVA, 480 V
    EXPECT_EQ(mg.transformer.lv_kv, 0.48) << mg.name;
    EXPECT_EQ(mg.transformer.hv_kv, 4.16) << mg.name;
    EXPECT_EQ(mg.transformer.x_percent, 5.0) << mg.name;
    EXPECT_EQ(mg.transformer.r_percent, 0.5) << mg.name;
  }
  const std::vector<std::vector<std::string>> breakers{
      {"13-18", "mg1", "mg2", "13", "18", "br13-18", "l13"}, {"13-152", "mg1", "mg4", "13", "152", "sw2", ""},
      {"18-135", "mg2", "mg3", "18", "135", "sw3", ""},      {"60-160", "mg4", "mg5", "60", "160", "sw4", ""},
      {"72-76", "mg5", "mg6", "72", "76", "br72-76", "l73"}, {"97-197", "mg5", "mg7", "97", "197", "sw5", ""}};
  ASSERT_EQ(l.breakers.size(), breakers.size());
  for (std::size_t k = 0; k < breakers.size(); ++k) {
    const InterMgBreaker& b = l.breakers[k];
    EXPECT_EQ((std::vector<std::string>{b.name, b.mg_a, b.mg_b, b.bus_a, b.bus_b, b.switch_line, b.series_on_line}),
              breakers[k]);
    EXPECT_FALSE(b.closed) << b.name;
  }
  ASSERT_EQ(l.ties.size(), 2u);
  EXPECT_EQ(l.ties[0].switch_line + " " + l.ties[0].bus_a + "-" + l.ties[0].bus_b, "sw7 151-300");
  EXPECT_EQ(l.ties[1].switch_line + " " + l.ties[1].bus_a + "-" + l.ties[1].bus_b, "sw8 54-94");
  EXPECT_EQ(l.grid_switch, "sw1");
  EXPECT_FALSE(l.grid_switch_closed);
  EXPECT_EQ(l.substation_buses, (std::vector<std::string>{"150", "150r"}));
  // The MG adjacency: one edge per breaker, none of them parallel.
  EXPECT_FALSE(l.communication_edges.has_value());
  EXPECT_EQ(l.communication_graph(), (std::vector<std::pair<std::size_t, std::size_t>>{
                                         {0, 1}, {0, 3}, {1, 2}, {3, 4}, {4, 5}, {4, 6}}));
}

// BRIEF section 3 table: the load of each microgrid (kW, kvar), an independent record of the
// partition. The loads' total is 3490 kW / 1920 kvar.
TEST(NmgLayout, MicrogridLoadsMatchTheBriefTable) {
  const network::Network net = ieee123_at_published_taps();
  const NmgLayout layout = ieee123_nmg7_layout();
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
  for (const Microgrid& mg : ieee123_nmg7_layout().microgrids) {
    const network::Bus* bus = net.find_bus(mg.pcc_bus);
    ASSERT_NE(bus, nullptr) << mg.name;
    EXPECT_EQ(bus->nodes, (std::vector<int>{1, 2, 3})) << mg.name;
  }
}

TEST(NmgLayout, ABusInTwoMicrogridsOrInNoneIsReported) {
  NmgLayout l = ieee123_nmg7_layout();
  buses_of(l, "mg2").push_back("7");
  std::erase(buses_of(l, "mg1"), "34");
  const std::vector<LayoutProblem> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "bus 7: in both microgrid mg1 and microgrid mg2", "microgrids[1].buses[18]"))
      << all(problems);
  EXPECT_TRUE(mentions(problems, "bus 34: in no microgrid")) << all(problems);
}

TEST(NmgLayout, UnknownBusIsReported) {
  NmgLayout l = ieee123_nmg7_layout();
  buses_of(l, "mg3").push_back("999");
  const std::vector<LayoutProblem> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "microgrid mg3: bus 999 is not in the feeder", "microgrids[2].buses[19]"))
      << all(problems);
}

TEST(NmgLayout, BreakerThatDoesNotJoinWhatItClaimsIsReported) {
  NmgLayout l = ieee123_nmg7_layout();
  for (InterMgBreaker& b : l.breakers) {
    if (b.name == "13-152") b.switch_line = "sw4";
    if (b.name == "97-197") b.mg_b = "mg6";
  }
  const std::vector<LayoutProblem> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "breaker 13-152: line.sw4 joins 60 and 160, not 13 and 152", "breakers[1].switch_line"))
      << all(problems);
  EXPECT_TRUE(mentions(problems, "breaker 97-197: bus 197 is in microgrid mg7, not in mg6", "breakers[5].bus_b"))
      << all(problems);
}

TEST(NmgLayout, MissingBreakerLeavesTwoMicrogridsJoined) {
  NmgLayout l = ieee123_nmg7_layout();
  std::erase_if(l.breakers, [](const InterMgBreaker& b) { return b.name == "13-18"; });
  const std::vector<LayoutProblem> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "line.l13: joins bus 13 (microgrid mg1) and bus 18 (microgrid mg2)")) << all(problems);
}

TEST(NmgLayout, MicrogridThatIsNotOneIslandIsReported) {
  NmgLayout l = ieee123_nmg7_layout();
  // Bus 52 moved to MG1: MG4 loses its head, and 52 is not connected to the rest of MG1.
  std::erase(buses_of(l, "mg4"), "52");
  buses_of(l, "mg1").push_back("52");
  const std::vector<LayoutProblem> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "microgrid mg1: not one island with the breakers open")) << all(problems);
  EXPECT_TRUE(mentions(problems, "microgrid mg4: not one island with the breakers open")) << all(problems);
}

TEST(NmgLayout, PccBusProblemsNameAnUnknownBusAndABusOfAnotherMicrogrid) {
  const network::Network net = ieee123_at_published_taps();
  Microgrid mg = ieee123_nmg7_layout().microgrid("mg2");
  EXPECT_TRUE(pcc_bus_problems(net, mg).empty()) << all(pcc_bus_problems(net, mg));
  mg.pcc_bus = "1055";
  EXPECT_EQ(pcc_bus_problems(net, mg), std::vector<std::string>{"PCC bus 1055 is not a bus of the feeder"});
  mg.pcc_bus = "8";  // three-phase, in mg1
  EXPECT_EQ(pcc_bus_problems(net, mg), std::vector<std::string>{"PCC bus 8 is not one of its buses"});
}

TEST(NmgLayout, SinglePhasePccBusIsReported) {
  NmgLayout l = ieee123_nmg7_layout();
  const_cast<Microgrid&>(l.microgrid("mg1")).pcc_bus = "3";
  const std::vector<LayoutProblem> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "microgrid mg1: PCC bus 3 has no phase 1", "microgrids[0].inverter.bus")) << all(problems);
  EXPECT_THROW(build_nmg_network(ieee123_at_published_taps(), l), LayoutError);
}

TEST(NmgNetwork, EditsAddTheNewBreakersLandTheTiesAndAddOneSlotPerMicrogrid) {
  const NmgNetwork nmg = build_nmg_network(ieee123_at_published_taps(), ieee123_nmg7_layout());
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

// Each slot is built with its own microgrid's transformer and rating (a second NMG on a
// 24.9 kV feeder sets hv_kv per slot), not one set for all: MG4's inverter moved to bus 610,
// the 0.48 kV side of XFM1, behind a 0.48/0.48 kV unit.
TEST(NmgNetwork, EachSlotTakesItsMicrogridsTransformerAndRating) {
  NmgLayout l = ieee123_nmg7_layout();
  Microgrid& mg4 = const_cast<Microgrid&>(l.microgrid("mg4"));
  mg4.pcc_bus = "610";
  mg4.transformer = {.lv_kv = 0.48, .hv_kv = 0.48, .x_percent = 6.0, .r_percent = 1.0};
  mg4.rating_kva = 1500.0;
  const NmgNetwork nmg = build_nmg_network(ieee123_at_published_taps(), l);
  int seen = 0;
  for (const network::Transformer& t : nmg.network.transformers) {
    if (t.name != slot_name("mg3") && t.name != slot_name("mg4")) continue;
    ++seen;
    const bool changed = t.name == slot_name("mg4");
    EXPECT_EQ(t.windings[1].terminal.bus, changed ? "610" : "47") << t.name;
    EXPECT_EQ(t.windings[0].kv_rated, 0.48) << t.name;
    EXPECT_EQ(t.windings[1].kv_rated, changed ? 0.48 : 4.16) << t.name;
    EXPECT_EQ(t.windings[1].kva_rated, changed ? 1500.0 : 1000.0) << t.name;
    EXPECT_EQ(t.xhl_percent, changed ? 6.0 : 5.0) << t.name;
    EXPECT_EQ(t.windings[0].r_percent + t.windings[1].r_percent, changed ? 1.0 : 0.5) << t.name;
  }
  EXPECT_EQ(seen, 2);
}

// A slot's feeder winding at another voltage than its PCC bus's base is reported at its field.
TEST(NmgLayout, ATransformerVoltageOtherThanItsBussIsReported) {
  NmgLayout l = ieee123_nmg7_layout();
  const_cast<Microgrid&>(l.microgrid("mg3")).transformer.hv_kv = 24.9;
  const std::vector<LayoutProblem> problems = layout_problems(ieee123_at_published_taps(), l);
  EXPECT_TRUE(mentions(problems, "microgrid mg3: transformer hv_kv 24.9 kV is not the 4.16 kV base of its PCC bus 47",
                       "microgrids[2].inverter.transformer.hv_kv"))
      << all(problems);
  EXPECT_EQ(problems.size(), 1u) << all(problems);
}

}  // namespace
}  // namespace nmg::feeder::test
