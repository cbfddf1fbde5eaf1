// The reader against hand-computed values, one supported syntax per test.
#include "nmg/network/opendss_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace nmg::network {
namespace {

Network read(const std::string& text) { return read_opendss_text(text, "memory.dss"); }

const std::string kSource = "New Circuit.t basekv=4.16 bus1=src\n";

// Values are exact decimal inputs scaled once: 1e-12 relative covers the rounding.
constexpr double kRel = 1e-12;

TEST(OpenDssReader, LineCodeLowerTriangleWithUnitsGivesWholeSectionOhmsAndFarads) {
  const Network n = read(kSource +
                         "New LineCode.c nphases=2 units=mi\n"
                         "~ rmatrix=(0.3 | 0.1 0.4) xmatrix=[1.0 | 0.5 1.2] cmatrix=(10 | -2 12)\n"
                         "New Line.l bus1=src.1.2 bus2=b.1.2 linecode=c length=500 units=ft\n");
  ASSERT_EQ(n.lines.size(), 1u);
  const Line& l = n.lines[0];
  const double miles = 500.0 / 5280.0;
  EXPECT_EQ(l.phases, 2);
  EXPECT_NEAR(l.r_ohm(0, 0), 0.3 * miles, kRel);
  EXPECT_NEAR(l.r_ohm(0, 1), 0.1 * miles, kRel);
  EXPECT_NEAR(l.r_ohm(1, 0), 0.1 * miles, kRel);
  EXPECT_NEAR(l.x_ohm(1, 1), 1.2 * miles, kRel);
  EXPECT_NEAR(l.c_farad(0, 1), -2e-9 * miles, 1e-21);
  EXPECT_NEAR(l.c_farad(1, 1), 12e-9 * miles, 1e-21);
  ASSERT_TRUE(l.length_m.has_value());
  EXPECT_NEAR(*l.length_m, 500 * 0.3048, 1e-9);
  EXPECT_EQ(l.linecode, "c");
}

TEST(OpenDssReader, LineLengthIsInTheLineCodeUnitWhenTheLineGivesNone) {
  const Network n = read(kSource +
                         "New LineCode.k nphases=1 units=kft rmatrix=[0.25] xmatrix=[0.5] cmatrix=[2]\n"
                         "New Line.l phases=1 bus1=src.2 bus2=b.2 linecode=k length=0.3\n");
  EXPECT_NEAR(n.lines[0].r_ohm(0, 0), 0.075, kRel);
  EXPECT_NEAR(*n.lines[0].length_m, 0.3 * 304.8, 1e-9);
}

TEST(OpenDssReader, SequenceImpedancesGiveSelfAndMutualTerms) {
  // Zs = (2 Z1 + Z0) / 3, Zm = (Z0 - Z1) / 3; no unit anywhere: per unit length times length.
  const Network n = read(kSource + "New Line.l bus1=src bus2=b r1=0.1 r0=0.4 x1=0.3 x0=0.9 c1=3 c0=6 length=2\n");
  const Line& l = n.lines[0];
  EXPECT_EQ(l.phases, 3);
  EXPECT_NEAR(l.r_ohm(0, 0), 2 * 0.2, kRel);
  EXPECT_NEAR(l.r_ohm(0, 2), 2 * 0.1, kRel);
  EXPECT_NEAR(l.x_ohm(1, 1), 2 * 0.5, kRel);
  EXPECT_NEAR(l.x_ohm(2, 1), 2 * 0.2, kRel);
  EXPECT_NEAR(l.c_farad(0, 0), 2 * 4e-9, 1e-20);
  EXPECT_NEAR(l.c_farad(0, 1), 2 * 1e-9, 1e-20);
  EXPECT_FALSE(l.length_m.has_value());
  EXPECT_EQ(l.from.nodes, (std::vector<int>{1, 2, 3}));  // default nodes of a 3-phase line
}

TEST(OpenDssReader, SwitchYesSetsOpenDssSideEffectsAndOpenCommandOpensIt) {
  const Network n = read(kSource +
                         "New Line.s1 phases=3 bus1=src bus2=b switch=yes\n"
                         "New Line.s2 phases=3 bus1=b bus2=c switch=y r1=1e-3 r0=1e-3 x1=0 x0=0 c1=0 c0=0\n"
                         "Open Line.s2 term=2\n");
  // switch=y: r1=x1=r0=x0=1, length 0.001 (OpenDSS documentation of Line.switch).
  EXPECT_TRUE(n.lines[0].is_switch);
  EXPECT_NEAR(n.lines[0].r_ohm(0, 0), 0.001, kRel);
  EXPECT_NEAR(n.lines[0].x_ohm(0, 0), 0.001, kRel);
  EXPECT_TRUE(n.lines[0].closed);
  EXPECT_NEAR(n.lines[1].r_ohm(0, 0), 1e-6, 1e-18);
  EXPECT_NEAR(n.lines[1].r_ohm(0, 1), 0.0, 1e-18);
  EXPECT_FALSE(n.lines[1].closed);
}

TEST(OpenDssReader, BusNamesAreCaseInsensitiveAndNodeSuffixesKeepTheirOrder) {
  const Network n = read(kSource + "New Line.L phases=2 Bus1=SRC.3.1 Bus2=BusB.3.1 r1=1 x1=1\n");
  EXPECT_EQ(n.lines[0].from.bus, "src");
  EXPECT_EQ(n.lines[0].to.bus, "busb");
  EXPECT_EQ(n.lines[0].from.nodes, (std::vector<int>{3, 1}));
  ASSERT_NE(n.find_bus("BUSB"), nullptr);
  EXPECT_EQ(n.find_bus("busb")->nodes, (std::vector<int>{1, 3}));
}

TEST(OpenDssReader, CommentsContinuationsMoreAndBlockCommentsAreHonoured) {
  const Network n = read(kSource +
                         "! a comment line\n"
                         "New Load.a bus1=src.1 phases=1 // trailing comment\n"
                         "~ kV=2.4 kW=10 ! another\n"
                         "more kvar=5\n"
                         "/* block comment\n"
                         "New Load.ignored bus1=src.2 phases=1\n"
                         "*/\n"
                         "   \n"
                         "m model=2\n");
  ASSERT_EQ(n.loads.size(), 1u);
  EXPECT_EQ(n.loads[0].model, LoadModel::constant_impedance);
  EXPECT_NEAR(n.loads[0].q_var, 5000.0, 1e-9);
  EXPECT_NEAR(n.loads[0].kv_rated, 2.4, kRel);
}

TEST(OpenDssReader, LoadVoltageBandCvrFactorsAndZipvAreKeptWithTheirDefaults) {
  const Network n = read(kSource +
                         "New Load.e bus1=src model=4 kW=10 CVRwatts=0.8 CVRvars=3 vminpu=0.9 vmaxpu=1.1 vlowpu=0.4\n"
                         "New Load.z bus1=src model=8 kW=10 ZIPV=[0.2 0.3 0.5 0.1 0.6 0.3 0.7]\n"
                         "New Load.d bus1=src model=7 kW=10\n"
                         "Load.d.vminpu=0.85\n");
  ASSERT_EQ(n.loads.size(), 3u);
  const Load& e = n.loads[0];
  EXPECT_EQ(e.model, LoadModel::exponential);
  EXPECT_EQ(e.cvr_watts, 0.8);
  EXPECT_EQ(e.cvr_vars, 3.0);
  EXPECT_EQ(e.vmin_pu, 0.9);
  EXPECT_EQ(e.vmax_pu, 1.1);
  EXPECT_EQ(e.vlow_pu, 0.4);
  const Load& z = n.loads[1];
  EXPECT_EQ(z.model, LoadModel::zipv);
  const std::array<double, 7> zipv{0.2, 0.3, 0.5, 0.1, 0.6, 0.3, 0.7};
  EXPECT_EQ(z.zipv, zipv);
  const Load& d = n.loads[2];  // OpenDSS defaults, and the shorthand edit
  EXPECT_EQ(d.model, LoadModel::constant_p_fixed_x);
  EXPECT_EQ(d.vmin_pu, 0.85);
  EXPECT_EQ(d.vmax_pu, 1.05);
  EXPECT_EQ(d.vlow_pu, 0.5);
  EXPECT_EQ(d.cvr_watts, 1.0);
  EXPECT_EQ(d.cvr_vars, 2.0);
}

TEST(OpenDssReader, SolutionControlsOfTheIeeeFilesAreAccepted) {
  EXPECT_NO_THROW(read(kSource + "set maxiterations=100\nSet Controlmode=OFF\n"));
}

TEST(OpenDssReader, WyeAndDeltaLoadsSplitIntoPerPhasePieces) {
  const Network n = read(kSource +
                         "New Load.y3 bus1=src phases=3 conn=wye model=5 kV=4.16 kW=300 kvar=150\n"
                         "New Load.d1 bus1=src.1.2 phases=1 conn=delta kV=4.16 kW=40 kvar=20\n"
                         "New Load.d3 bus1=src phases=3 conn=delta kV=4.16 kW=90 pf=0.8\n"
                         "New Load.y1 bus1=src.3 phases=1 kV=2.4 kW=20 kvar=10\n");
  const Load& y3 = n.loads[0];
  EXPECT_EQ(y3.model, LoadModel::constant_current);
  ASSERT_EQ(y3.pieces.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(y3.pieces[static_cast<std::size_t>(k)].from_node, k + 1);
    EXPECT_EQ(y3.pieces[static_cast<std::size_t>(k)].to_node, 0);
    EXPECT_NEAR(y3.pieces[static_cast<std::size_t>(k)].p_w, 100e3, 1e-6);
    EXPECT_NEAR(y3.pieces[static_cast<std::size_t>(k)].q_var, 50e3, 1e-6);
    EXPECT_NEAR(y3.pieces[static_cast<std::size_t>(k)].v_rated_v, 4160.0 / std::sqrt(3.0), 1e-9);
  }
  const Load& d1 = n.loads[1];
  ASSERT_EQ(d1.pieces.size(), 1u);
  EXPECT_EQ(d1.pieces[0].from_node, 1);
  EXPECT_EQ(d1.pieces[0].to_node, 2);
  EXPECT_NEAR(d1.pieces[0].v_rated_v, 4160.0, 1e-9);
  const Load& d3 = n.loads[2];
  ASSERT_EQ(d3.pieces.size(), 3u);
  EXPECT_EQ(d3.pieces[2].from_node, 3);
  EXPECT_EQ(d3.pieces[2].to_node, 1);
  EXPECT_NEAR(d3.q_var, 90e3 * 0.75, 1e-6);  // pf 0.8: Q = P tan(acos 0.8) = 0.75 P
  EXPECT_NEAR(n.loads[3].pieces[0].v_rated_v, 2400.0, 1e-9);
  EXPECT_EQ(n.loads[3].pieces[0].from_node, 3);
}

TEST(OpenDssReader, CapacitorSusceptanceFromKvarAndKv) {
  const Network n = read(kSource +
                         "New Capacitor.c3 bus1=src phases=3 kVAR=600 kV=4.16\n"
                         "New Capacitor.c1 bus1=src.2 phases=1 kVAR=50 kV=2.402\n");
  // Q = B V^2 per phase: 200 kvar at 4160/sqrt(3) V; 50 kvar at 2402 V.
  EXPECT_NEAR(n.capacitors[0].pieces[1].b_siemens, 600e3 / (4160.0 * 4160.0), 1e-15);
  EXPECT_NEAR(n.capacitors[1].pieces[0].b_siemens, 50e3 / (2402.0 * 2402.0), 1e-15);
  EXPECT_EQ(n.capacitors[1].pieces[0].from_node, 2);
}

TEST(OpenDssReader, TransformerArraysWindingSyntaxLoadLossAndLike) {
  const Network n = read(kSource +
                         "new transformer.reg3a phases=1 windings=2 bank=reg3 buses=[src.1 r.1] conns=[wye wye]\n"
                         "~ kvs=[2.402 2.402] kvas=[2000 2000] XHL=.01 %LoadLoss=0.00001 ppm=0.0\n"
                         "new transformer.reg3c like=reg3a buses=[src.3 r.3]\n"
                         "New Transformer.x Phases=3 Windings=2 Xhl=2.72\n"
                         "~ wdg=1 bus=src conn=Delta kv=4.16 kva=150 %r=0.635\n"
                         "~ wdg=2 bus=low conn=Delta kv=0.48 kva=150 %r=(1.27 2 /)\n"
                         "Set VoltageBases=[4.16, 0.48]\n");
  ASSERT_EQ(n.transformers.size(), 3u);
  const Transformer& c = n.transformers[1];
  EXPECT_EQ(c.name, "reg3c");
  EXPECT_EQ(c.bank, "reg3");
  EXPECT_EQ(c.phases, 1);
  EXPECT_NEAR(c.windings[0].r_percent, 0.000005, 1e-15);  // %LoadLoss split over two windings
  EXPECT_NEAR(c.xhl_percent, 0.01, kRel);
  EXPECT_NEAR(c.ppm_antifloat, 0.0, 0.0);
  EXPECT_EQ(c.windings[1].terminal.bus, "r");
  EXPECT_EQ(c.windings[1].terminal.nodes, (std::vector<int>{3, 0}));
  const Transformer& x = n.transformers[2];
  EXPECT_EQ(x.windings[1].connection, Connection::delta);
  EXPECT_NEAR(x.windings[1].r_percent, 0.635, kRel);
  EXPECT_NEAR(x.ppm_antifloat, 1.0, 0.0);  // OpenDSS default
  EXPECT_NEAR(n.find_bus("low")->base_kv_ll, 0.48, kRel);
  EXPECT_NEAR(n.find_bus("r")->base_kv_ll, 4.16, kRel);
}

TEST(OpenDssReader, EditAndClassNamePropertyShorthandChangeAnExistingElement) {
  const Network n = read(kSource +
                         "New Line.l bus1=src bus2=b r1=1 x1=1 length=1\n"
                         "Edit Line.l length=3\n"
                         "Line.l.r1=2\n");
  EXPECT_NEAR(n.lines[0].r_ohm(0, 0) - n.lines[0].r_ohm(0, 1), 2.0 * 3.0, 1e-12);  // Z1 = Zs - Zm
}

TEST(OpenDssReader, SourceFromResistanceAndReactanceOrShortCircuitLevels) {
  const Network a = read("New object=circuit.ieee basekv=4.16 Bus1=150 pu=1.00 R1=0 X1=0.0001 R0=0 X0=0.0001\n");
  ASSERT_EQ(a.sources.size(), 1u);
  EXPECT_EQ(a.name, "ieee");
  EXPECT_NEAR(a.sources[0].z_ohm(0, 0).imag(), 0.0001, 1e-15);
  EXPECT_NEAR(std::abs(a.sources[0].z_ohm(0, 1)), 0.0, 1e-15);

  const Network b = read("new circuit.x basekv=115 pu=1.0001 phases=3 bus1=s Angle=30 MVAsc3=20000 MVASC1=21000\n");
  const auto& z = b.sources[0].z_ohm;
  const std::complex<double> z1 = z(0, 0) - z(0, 1);
  const std::complex<double> z0 = z(0, 0) + 2.0 * z(0, 1);
  // |Z1| = kV^2 / MVAsc3 with X1/R1 = 4; |2 Z1 + Z0| = 3 kV^2 / MVAsc1 with X0/R0 = 3 (OpenDSS defaults).
  EXPECT_NEAR(std::abs(z1), 115.0 * 115.0 / 20000.0, 1e-12);
  EXPECT_NEAR(z1.imag() / z1.real(), 4.0, 1e-12);
  EXPECT_NEAR(std::abs(2.0 * z1 + z0), 3.0 * 115.0 * 115.0 / 21000.0, 1e-12);
  EXPECT_NEAR(z0.imag() / z0.real(), 3.0, 1e-12);
  EXPECT_NEAR(b.sources[0].angle_deg, 30.0, 0.0);
}

TEST(OpenDssReader, RedirectAndCompileAreRelativeToTheRedirectingFile) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("nmg_reader_redirect_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "sub");
  std::ofstream(dir / "master.dss") << "New Circuit.t basekv=4.16 bus1=src\nCompile sub/Part.DSS\n";
  std::ofstream(dir / "sub" / "Part.DSS") << "redirect codes.dss\nNew Line.l bus1=src bus2=b linecode=k length=1\n";
  std::ofstream(dir / "sub" / "CODES.dss") << "New LineCode.k nphases=3 r1=1 x1=1\n";  // other case on disk
  const Network n = read_opendss(dir / "master.dss");
  EXPECT_EQ(n.lines.size(), 1u);
  EXPECT_EQ(n.lines[0].linecode, "k");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nmg::network
