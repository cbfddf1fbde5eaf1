#pragma once
// Constant-impedance load and capacitor bank: N uncoupled branches, each a parallel
// R || L || C. Parallel, because a constant-Z load given as P and Q at nominal voltage
// maps onto G = P/V^2 and B = Q/V^2 one to one (OpenDSS builds its load admittance the
// same way), and an absent element is simply an infinite R or L, or a zero C.
// The branches connect phase to neutral (wye, grounded or floating) or phase to phase
// (delta); single- and two-phase loads are N = 1 or 2.
// The branches are uncoupled, so the trapezoidal companions of rl_companion.hpp and
// c_companion.hpp reduce to their diagonal case, kept here as per-phase vectors (a
// third of the work of a 3x3 companion; loads are half the components of a feeder):
//   inductor (R = 0):  G_L = h / 2L,  ih_L(n) = G_L v(n) + i_L(n)
//   capacitor:         G_C = 2C / h,  ih_C(n) = -(G_C v(n) + i_C(n))
// and for a backward-Euler half step, with the same G: ih_L(n) = i_L(n), ih_C(n) = -G_C v(n).

#include <array>
#include <limits>

#include "nmg/emt/component.hpp"

namespace nmg::emt {

struct PhaseImpedance {
  static constexpr double kAbsent = std::numeric_limits<double>::infinity();
  double r_ohm = kAbsent;  ///< parallel resistance (infinite: none)
  double l_h = kAbsent;    ///< parallel inductance (infinite: none)
  double c_f = 0.0;        ///< parallel capacitance (zero: none)

  /// The branch that draws p_w and q_var (q > 0 inductive) at v_rms across it.
  static PhaseImpedance from_power(double p_w, double q_var, double v_rms, double frequency_hz);
};

template <int N>
struct BranchTerminals {
  Nodes<N> from;
  Nodes<N> to;
};

/// Phase k -> neutral; neutral = kGround for a grounded wye, or a node of its own.
template <int N>
BranchTerminals<N> wye_terminals(const Nodes<N>& phases, NodeIndex neutral) {
  BranchTerminals<N> t{phases, {}};
  t.to.fill(neutral);
  return t;
}

/// Branches a-b, b-c, c-a.
inline BranchTerminals<3> delta_terminals(const Nodes<3>& phases) {
  return {phases, {phases[1], phases[2], phases[0]}};
}

template <int N>
class ImpedanceLoad final : public ComponentImpl<ImpedanceLoad<N>> {
 public:
  ImpedanceLoad(std::string name, const BranchTerminals<N>& terminals, const std::array<PhaseImpedance, N>& phases);

  void prepare(const PrepareContext& ctx) override;
  void stamp_matrix(MatrixStamper& m) const override;
  void stamp_history(RhsView rhs) const override;
  void set_next_step_rule(IntegrationRule rule) override;
  void update(SolutionView x) override;
  void initialize_from_phasors(const PhasorView& v, double omega_rad_s) override;
  void reset_state() override;

  /// Total branch currents from -> to after the last step.
  const Vec<N>& current_a() const { return i_a_; }
  /// Current in the resistive part only (its losses are the load's active power).
  Vec<N> resistive_current_a() const { return g_r_s_.cwiseProduct(v_v_); }
  const Vec<N>& voltage_v() const { return v_v_; }

 private:
  void refresh_history();

  BranchTerminals<N> t_;
  Vec<N> g_r_s_ = Vec<N>::Zero();
  Vec<N> inverse_l_per_h_ = Vec<N>::Zero();  // 0 where there is no inductance
  Vec<N> c_f_ = Vec<N>::Zero();
  Vec<N> g_l_s_ = Vec<N>::Zero(), g_c_s_ = Vec<N>::Zero();
  Vec<N> i_l_a_ = Vec<N>::Zero(), i_c_a_ = Vec<N>::Zero();
  Vec<N> ih_a_ = Vec<N>::Zero();  // ih_L + ih_C
  Vec<N> ih_l_a_ = Vec<N>::Zero(), ih_c_a_ = Vec<N>::Zero();
  Vec<N> i_a_ = Vec<N>::Zero();
  Vec<N> v_v_ = Vec<N>::Zero();
};

}  // namespace nmg::emt
