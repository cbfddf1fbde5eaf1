// Short-circuit study of tiny circuits against hand calculations from sequence impedances.
#include "nmg/network/opendss_reader.hpp"
#include "nmg/powerflow/short_circuit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace nmg::powerflow {
namespace {

using C = std::complex<double>;

const C kA = std::polar(1.0, -2.0 * std::numbers::pi / 3.0);  // phase-b rotation
const double kSqrt3 = std::sqrt(3.0);

// Both methods solve the same linear equations in double precision; the matrices are
// well conditioned (ohms to tens of ohms), so 1e-9 relative leaves a wide margin over round-off
// while the brief asks for 1e-6.
constexpr double kRel = 1e-9;

void expect_near(C actual, C expected, const std::string& what) {
  EXPECT_LT(std::abs(actual - expected), kRel * std::abs(expected)) << what << ": " << actual << " vs " << expected;
}

const BusFault& fault(const ShortCircuitResult& r, const std::string& bus, FaultKind kind, std::vector<int> nodes) {
  for (const BusFault& f : r.faults)
    if (f.bus == bus && f.kind == kind && f.nodes == nodes) return f;
  throw std::out_of_range("no such fault at " + bus);
}

// ---- One line from a Thevenin source --------------------------------------------------------

// 12.47 kV source, Z1 = 0.5 + j2, Z0 = 1 + j6 ohm; then a 3-phase line given by its full phase
// impedance matrix, transposed-equivalent (equal self Zs and mutual Zm), no charging.
const double kV = 12470.0 / kSqrt3;
const C kZ1Source(0.5, 2.0), kZ0Source(1.0, 6.0);
const C kZsLine(0.4, 1.2), kZmLine(0.1, 0.5);
// By hand from the matrix: the sequence transform of [Zs Zm Zm; Zm Zs Zm; Zm Zm Zs] is
// diag(Zs + 2 Zm, Zs - Zm, Zs - Zm).
const C kZ1Line = kZsLine - kZmLine;         // 0.3 + j0.7
const C kZ0Line = kZsLine + 2.0 * kZmLine;   // 0.6 + j2.2

network::Network one_line() {
  return network::read_opendss_text(
      "New Circuit.t basekv=12.47 bus1=s pu=1 R1=0.5 X1=2 R0=1 X0=6\n"
      "New Line.l bus1=s bus2=b phases=3 length=1\n"
      "~ rmatrix=[0.4 | 0.1 0.4 | 0.1 0.1 0.4] xmatrix=[1.2 | 0.5 1.2 | 0.5 0.5 1.2] cmatrix=[0 | 0 0 | 0 0 0]\n",
      "one_line.dss");
}

// The classical formulas at a bus with sequence impedances z1 (= z2) and z0, prefault E per phase.
void expect_sequence_formulas(const ShortCircuitResult& r, const std::string& bus, C z1, C z0, double rf) {
  const C va(kV, 0.0), vb = kV * kA, vc = kV * kA * kA;
  const BusFault& f3 = fault(r, bus, FaultKind::three_phase, {1, 2, 3});
  expect_near(f3.current_a[0], va / (z1 + rf), bus + " 3ph a");
  expect_near(f3.current_a[1], vb / (z1 + rf), bus + " 3ph b");
  expect_near(f3.current_a[2], vc / (z1 + rf), bus + " 3ph c");
  expect_near(positive_sequence_a(f3), va / (z1 + rf), bus + " 3ph positive sequence");
  // I_LL = sqrt(3) V / (Z1 + Z2): as phasors (Vp - Vq) / (Z1 + Z2 + 2 Rf), |Vp - Vq| = sqrt(3) V.
  const BusFault& fbc = fault(r, bus, FaultKind::line_to_line, {2, 3});
  expect_near(fbc.current_a[0], (vb - vc) / (2.0 * z1 + 2.0 * rf), bus + " LL bc, b");
  expect_near(fbc.current_a[1], -(vb - vc) / (2.0 * z1 + 2.0 * rf), bus + " LL bc, c");
  EXPECT_NEAR(std::abs(fbc.current_a[0]), kSqrt3 * kV / std::abs(2.0 * z1 + 2.0 * rf), kRel * std::abs(fbc.current_a[0]));
  // I_SLG = 3 V / (Z1 + Z2 + Z0 + 3 Rf).
  expect_near(fault(r, bus, FaultKind::line_to_ground, {1}).current_a[0], 3.0 * va / (2.0 * z1 + z0 + 3.0 * rf),
              bus + " SLG a");
  expect_near(fault(r, bus, FaultKind::line_to_ground, {3}).current_a[0], 3.0 * vc / (2.0 * z1 + z0 + 3.0 * rf),
              bus + " SLG c");
}

TEST(ShortCircuitAnalytic, BoltedFaultsAtTheLineEndFollowTheSequenceFormulas) {
  const ShortCircuitResult r = short_circuit_study(one_line());
  expect_sequence_formulas(r, "b", kZ1Source + kZ1Line, kZ0Source + kZ0Line, 0.0);
  expect_sequence_formulas(r, "s", kZ1Source, kZ0Source, 0.0);
  EXPECT_EQ(r.buses_studied, 2u);
  EXPECT_EQ(r.faults.size(), 2u * (1 + 3 + 3));  // per bus: 3ph, three LL pairs, three SLG
}

TEST(ShortCircuitAnalytic, AFaultResistanceAddsToEachFaultedPhase) {
  const ShortCircuitResult r = short_circuit_study(one_line(), {.r_fault_ohm = 2.5});
  expect_sequence_formulas(r, "b", kZ1Source + kZ1Line, kZ0Source + kZ0Line, 2.5);
}

TEST(ShortCircuitAnalytic, LoadsAndCapacitorsAreLeftOut) {
  network::Network net = one_line();
  const ShortCircuitResult bare = short_circuit_study(net);
  net = network::read_opendss_text(
      "New Circuit.t basekv=12.47 bus1=s pu=1 R1=0.5 X1=2 R0=1 X0=6\n"
      "New Line.l bus1=s bus2=b phases=3 length=1\n"
      "~ rmatrix=[0.4 | 0.1 0.4 | 0.1 0.1 0.4] xmatrix=[1.2 | 0.5 1.2 | 0.5 0.5 1.2] cmatrix=[0 | 0 0 | 0 0 0]\n"
      "New Load.l bus1=b phases=3 kV=12.47 kW=3000 kvar=1000 model=2\n"
      "New Load.n bus1=b.1.4 phases=1 kV=7.2 kW=100\n"  // node b.4 exists only for this load
      "New Capacitor.c bus1=b phases=3 kV=12.47 kvar=600\n",
      "one_line_loaded.dss");
  const ShortCircuitResult loaded = short_circuit_study(net);
  ASSERT_EQ(loaded.faults.size(), bare.faults.size());
  for (std::size_t k = 0; k < bare.faults.size(); ++k)
    for (std::size_t p = 0; p < bare.faults[k].current_a.size(); ++p)
      EXPECT_EQ(loaded.faults[k].current_a[p], bare.faults[k].current_a[p]) << bare.faults[k].bus;
}

TEST(ShortCircuitAnalytic, NegativeFaultResistanceIsRejected) {
  EXPECT_THROW(short_circuit_study(one_line(), {.r_fault_ohm = -1.0}), std::invalid_argument);
}

// ---- Transformers -------------------------------------------------------------------------

// 115 kV source (Z1 = 1 + j10, Z0 = 2 + j30 ohm) and a 10 MVA 115/12.47 kV transformer,
// %r 0.5 per winding, XHL 8 %.
const double kVHigh = 115e3 / kSqrt3, kVLow = 12470.0 / kSqrt3;
const C kZ1High(1.0, 10.0), kZ0High(2.0, 30.0);
const double kTurns = 12.47 / 115.0;
const C kZTransformerLow = C(0.01, 0.08) * (12.47 * 12.47 / 10.0);  // on the 12.47 kV side, ohm

network::Network substation(const std::string& conns, const std::string& ppm) {
  return network::read_opendss_text(
      "New Circuit.t basekv=115 bus1=hv pu=1 R1=1 X1=10 R0=2 X0=30\n"
      "New Transformer.t phases=3 windings=2 buses=[hv lv] conns=" + conns +
          " kvs=[115 12.47] kvas=[10000 10000] %Rs=[0.5 0.5] XHL=8 ppm=" + ppm + "\n",
      "substation.dss");
}

TEST(ShortCircuitAnalytic, SlgOnTheGroundedWyeSideReturnsThroughTheTransformerOnly) {
  // Delta primary: the source's zero sequence cannot pass, Z0 at lv is the transformer's alone.
  const ShortCircuitResult r = short_circuit_study(substation("[delta wye]", "0"));
  const C z1 = kZ1High * kTurns * kTurns + kZTransformerLow;
  const C z0 = kZTransformerLow;
  const double slg = 3.0 * kVLow / std::abs(2.0 * z1 + z0);
  for (int p = 1; p <= 3; ++p)
    EXPECT_NEAR(std::abs(fault(r, "lv", FaultKind::line_to_ground, {p}).current_a[0]), slg, kRel * slg) << p;
  const double three_phase = kVLow / std::abs(z1);
  for (C i : fault(r, "lv", FaultKind::three_phase, {1, 2, 3}).current_a)
    EXPECT_NEAR(std::abs(i), three_phase, kRel * three_phase);
  // At the source bus the unloaded transformer adds nothing: the source's own Z1, Z0.
  const double slg_hv = 3.0 * kVHigh / std::abs(2.0 * kZ1High + kZ0High);
  EXPECT_NEAR(std::abs(fault(r, "hv", FaultKind::line_to_ground, {2}).current_a[0]), slg_hv, kRel * slg_hv);
}

TEST(ShortCircuitAnalytic, SlgOnAnUngroundedDeltaDrawsOnlyTheAntiFloatingCurrent) {
  // Grounded-wye primary, delta secondary: at lv the only path to ground is OpenDSS's
  // anti-floating conductance, ppm 1e-6 / (2 Zbase) at both ends of each winding, so 2 g per
  // delta corner and Z0 = 1 / (2 g).
  const ShortCircuitResult r = short_circuit_study(substation("[wye delta]", "1"));
  const double z_base_low = 12470.0 * 12470.0 / (10e6 / 3.0);  // delta winding, per phase
  const double g = 1e-6 / (2.0 * z_base_low);
  const C z1 = kZ1High * kTurns * kTurns + kZTransformerLow;
  const C z0 = 1.0 / (2.0 * g);
  const double expected = 3.0 * kVLow / std::abs(2.0 * z1 + z0);
  const double slg = std::abs(fault(r, "lv", FaultKind::line_to_ground, {1}).current_a[0]);
  // z0 (4.7e7 ohm) dwarfs z1 (about 2 ohm); what the hand formula leaves out is the same
  // conductance's effect on z1, of order z1 g = 4e-8.
  EXPECT_NEAR(slg, expected, 1e-6 * expected);
  EXPECT_LT(slg, 1e-3);  // amperes, against kA on the grounded side
  // Phase-to-phase faults on the delta side are fed normally.
  const double ll = kSqrt3 * kVLow / std::abs(2.0 * z1);
  EXPECT_NEAR(std::abs(fault(r, "lv", FaultKind::line_to_line, {1, 2}).current_a[0]), ll, 1e-6 * ll);
}

}  // namespace
}  // namespace nmg::powerflow
