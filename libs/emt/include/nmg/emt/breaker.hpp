#pragma once
// Breaker / switch: N poles between terminals a and b, operated together.
//
// Both states are resistances (closed 1 mOhm, open 1 MOhm by default), so the matrix
// pattern is the same in both and a state change is a numeric refactor only. Open is a
// large resistance rather than a true open circuit so that a bus left behind an open
// breaker with no other connection (an isolated, de-energized section) still has a
// defined voltage instead of a singular matrix; at 4.16 kV it leaks a few mA. Closed is
// 1 mOhm: three orders below the smallest series impedance of a feeder section at a
// 20 us step (2L/h of 50 ft of line is about 3 Ohm), so its conductance spread stays
// within 1e6 of the loads' and costs no accuracy in double precision.

#include "nmg/emt/component.hpp"

namespace nmg::emt {

struct BreakerParameters {
  double closed_r_ohm = 1e-3;
  double open_r_ohm = 1e6;
};

/// The part of a breaker the simulation and a relay need, independent of N.
class Switch : public Component {
 public:
  using Component::Component;
  bool closed() const { return closed_; }
  /// Takes effect at the start of the next step (one numeric refactor for all changes).
  void set_closed(bool closed);

 protected:
  virtual void on_state_change() = 0;
  bool closed_ = false;
};

template <int N>
class Breaker final : public ComponentImpl<Breaker<N>, Switch> {
 public:
  Breaker(std::string name, Nodes<N> a, Nodes<N> b, bool closed, BreakerParameters p = {});

  void prepare(const PrepareContext&) override {}
  void stamp_matrix(MatrixStamper& m) const override;
  void stamp_history(RhsView) const override {}
  void set_next_step_rule(IntegrationRule) override {}
  void update(SolutionView x) override;
  void initialize_from_phasors(const PhasorView& v, double omega_rad_s) override;
  void reset_state() override { i_a_.setZero(); }

  /// Pole currents a -> b after the last step.
  const Vec<N>& current_a() const { return i_a_; }
  double conductance_s() const { return g_s_; }
  /// A new closed resistance (an on-demand fault path's r_ohm): takes effect when it next
  /// closes, so set it while open; the pattern does not change.
  void set_closed_r_ohm(double r_ohm);

 private:
  void on_state_change() override;
  Nodes<N> a_, b_;
  BreakerParameters p_;
  double g_s_;
  Vec<N> i_a_ = Vec<N>::Zero();
};

}  // namespace nmg::emt
