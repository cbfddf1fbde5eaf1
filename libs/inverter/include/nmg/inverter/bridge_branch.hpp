#pragma once
// The two-level bridge and the inverter-side filter inductor as one EMT component: a
// Norton branch from the bridge legs (DC midpoint = ground) into the filter nodes,
// R_f + L_f per phase, whose bridge voltage enters as its exact volt-seconds per step.
//
// Why not an ideal voltage source at a bridge node in front of an inductor: the
// trapezoidal rule integrates a node voltage as h/2 (e(n) + e(n+1)), i.e. it treats e
// as piecewise linear between step ends. A switched leg is neither; imposing its step
// average as e(n+1) would spread each step's volt-seconds over two steps. Here, with
// v the filter-node voltage and e_avg(n) the exact average of the bridge voltage over
// [t_n, t_n+1] (from the crossing instants, or duty * V_dc for the averaged bridge):
//   L (i(n+1) - i(n)) + R h/2 (i(n) + i(n+1)) = h e_avg(n) - h/2 (v(n) + v(n+1)),
// the trapezoidal companion with e(n) + e(n+1) replaced by 2 e_avg(n):
//   i(n+1) = -G v(n+1) + [-G v(n) + B i(n)] + 2 G e_avg(n),
//   G = (R + 2L/h)^-1,  B = G (2L/h - R).
// The bracket is the history; 2 G e_avg is the source term set before each step. For a
// pure inductor the current at every step end is then exactly (1/L) times the integral
// of the switched waveform (tested); R and the filter node keep the trapezoidal rule.
// No extra unknowns and no bridge nodes: G sits on the filter-node diagonal.
// A backward-Euler half step (critical damping adjustment across a switching event),
//   L (i(n+1) - i(n)) + R h/2 i(n+1) = h/2 e_avg(n) - h/2 v(n+1),
// has the same G and gives i(n+1) = -G v(n+1) + [G 2L/h i(n)] + G e_avg(n). Both half
// steps take the whole step's e_avg, so the step's volt-seconds stay exact.

#include "nmg/emt/component.hpp"

namespace nmg::inverter {

class BridgeBranch final : public emt::ComponentImpl<BridgeBranch> {
 public:
  /// expected_step_s: the EMT step the controller was designed for (checked in prepare).
  BridgeBranch(std::string name, emt::Nodes<3> filter_nodes, double r_ohm, double l_h, double expected_step_s);

  void prepare(const emt::PrepareContext& ctx) override;
  void stamp_matrix(emt::MatrixStamper& m) const override;
  bool has_sources() const override { return true; }
  void stamp_sources(emt::RhsView rhs, double t_next_s) const override;
  void stamp_history(emt::RhsView rhs) const override;
  void set_next_step_rule(emt::IntegrationRule rule) override;
  void update(emt::SolutionView x) override;
  void initialize_from_phasors(const emt::PhasorView& v, double omega_rad_s) override;
  void reset_state() override;

  /// Average bridge leg voltages (to the DC midpoint) over the coming step.
  void set_step_average_voltage(const emt::Vec<3>& e_avg_v) { e_avg_v_ = e_avg_v; }
  const emt::Vec<3>& step_average_voltage_v() const { return e_avg_v_; }
  /// Bridge voltage phasor used by initialize_from_phasors (default 0).
  void set_initial_bridge_phasor(const emt::CVec<3>& e_peak_v) { e_init_v_ = e_peak_v; }
  /// Current from the bridge into the filter nodes after the last step.
  const emt::Vec<3>& current_a() const { return i_a_; }
  const emt::Nodes<3>& filter_nodes() const { return to_; }
  double conductance_s() const { return g_s_; }

 private:
  void refresh_history() { set_next_step_rule(emt::IntegrationRule::trapezoidal); }
  // G times the step's volt-seconds over e_avg: 2 G over a trapezoidal step, G over a half step.
  double source_gain_s() const { return rule_ == emt::IntegrationRule::trapezoidal ? 2.0 * g_s_ : g_s_; }

  emt::Nodes<3> to_;
  double g_s_ = 0.0, b_ = 0.0;
  emt::IntegrationRule rule_ = emt::IntegrationRule::trapezoidal;  // of the coming step
  emt::Vec<3> e_avg_v_ = emt::Vec<3>::Zero();
  emt::Vec<3> i_a_ = emt::Vec<3>::Zero();
  emt::Vec<3> v_v_ = emt::Vec<3>::Zero();
  emt::Vec<3> ih_a_ = emt::Vec<3>::Zero();
  double r_ohm_, l_h_, expected_step_s_;
  emt::CVec<3> e_init_v_ = emt::CVec<3>::Zero();
};

}  // namespace nmg::inverter
