// The solver never fails silently: singular or ill-conditioned matrices and NaN
// solutions are exceptions that name the unknown.
#include <gtest/gtest.h>

#include <limits>

#include "emt_test_support.hpp"
#include "nmg/emt/basic_elements.hpp"
#include "nmg/emt/controlled_source.hpp"
#include "nmg/emt/errors.hpp"

namespace nmg::emt::test {
namespace {

template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception";
  return {};
}

Circuit energized_circuit() {
  Circuit c;
  const NodeIndex s = c.add_node("src");
  c.add<SinusoidalVoltageSource<1>>("e", Nodes<1>{s}, Nodes<1>{kGround}, CVec<1>(100.0), kF60);
  c.add<Resistor>("load", s, kGround, 10.0);
  return c;
}

TEST(ErrorPaths, FloatingSubnetworkIsSingularAndNamed) {
  Circuit c = energized_circuit();
  const NodeIndex x = c.add_node("island.x"), y = c.add_node("island.y");
  c.add<Resistor>("r_island", x, y, 5.0);  // no path to ground
  const std::string what = message_of<SingularMatrixError>([&] { Simulation sim(std::move(c), {20e-6}); });
  EXPECT_NE(what.find("island."), std::string::npos) << what;
}

TEST(ErrorPaths, UnconnectedNodeIsRejectedByName) {
  Circuit c = energized_circuit();
  c.add_node("orphan");
  const std::string what = message_of<SingularMatrixError>([&] { Simulation sim(std::move(c), {20e-6}); });
  EXPECT_NE(what.find("orphan"), std::string::npos) << what;
}

TEST(ErrorPaths, ParallelIdealVoltageSourcesAreSingular) {
  Circuit c = energized_circuit();
  c.add<SinusoidalVoltageSource<1>>("e2", Nodes<1>{0}, Nodes<1>{kGround}, CVec<1>(100.0), kF60);
  EXPECT_THROW(Simulation(std::move(c), {20e-6}), SingularMatrixError);
}

// A node tied to ground only through 1e13 Ohm behind a 1 mOhm link: the last pivot is
// 16 orders below the first. Either KLU sees a zero pivot or the rcond check trips.
TEST(ErrorPaths, NearlyFloatingNodeIsRejectedAsIllConditioned) {
  Circuit c = energized_circuit();
  const NodeIndex x = c.add_node("x"), y = c.add_node("y");
  c.add<Resistor>("link", x, y, 1e-3);
  c.add<Resistor>("leak", x, kGround, 1e13);
  EXPECT_THROW(Simulation(std::move(c), {20e-6}), SolverError);
}

TEST(ErrorPaths, NanInjectionStopsTheStepNamingTheNode) {
  Circuit c = energized_circuit();
  const NodeIndex n = c.add_node("fed");
  c.add<Resistor>("r", n, kGround, 10.0);
  auto& inj = c.add<ControlledSource<1>>("inverter", SourceKind::current, Nodes<1>{n}, Nodes<1>{kGround});
  Simulation sim(std::move(c), {20e-6});
  sim.step();
  inj.set_value(Vec<1>::Constant(std::numeric_limits<double>::quiet_NaN()));
  const std::string what = message_of<NonFiniteSolutionError>([&] { sim.step(); });
  EXPECT_NE(what.find("fed"), std::string::npos) << what;
  EXPECT_NE(what.find("step 2"), std::string::npos) << what;
}

TEST(ErrorPaths, InvalidParametersAreRejectedAtConstruction) {
  EXPECT_THROW(Resistor("r", 0, kGround, 0.0), std::invalid_argument);
  EXPECT_THROW(Inductor("l", 0, kGround, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(Capacitor("c", 0, kGround, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace nmg::emt::test
