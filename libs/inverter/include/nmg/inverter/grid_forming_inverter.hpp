#pragma once
// One grid-forming battery inverter in the EMT plant: ideal DC link, two-level bridge
// (averaged or switching, interchangeable at any step), LCL filter, dual-loop control
// in dq, and the PCC measurements the agent reads at each control tick.
//
// Life in the plant (all per-step calls allocation-free):
//   GridFormingInverter inv(params, emt_step_s);
//   inv.attach(circuit, "ibr1", lv_terminal);      // bridge + L_f, C_f (+ R_d), L_g
//   Simulation sim(std::move(circuit), {emt_step_s});
//   loop: inv.before_step(sim.time_s()); sim.step(); inv.after_step(sim);
//   each control tick: inv.set_references(omega, v_peak, delta); read inv.measurements().
// The controller samples every control_sample_steps() EMT steps (after the step that
// ends on a sample instant) and holds the bridge voltage reference until the next one;
// its inverse Park uses the reference angle at the middle of the hold interval, so the
// held staircase has no half-sample phase lag at the fundamental.

#include <complex>
#include <cstdint>
#include <span>
#include <string>

#include "nmg/emt/circuit.hpp"
#include "nmg/emt/impedance_load.hpp"
#include "nmg/emt/line_section.hpp"
#include "nmg/emt/simulation.hpp"
#include "nmg/inverter/bridge_branch.hpp"
#include "nmg/inverter/carrier_pwm.hpp"
#include "nmg/inverter/inner_loops.hpp"
#include "nmg/inverter/pcc_meter.hpp"
#include "nmg/inverter/reference_angle.hpp"

namespace nmg::inverter {

enum class BridgeModel {
  averaged,   ///< leg voltage = (duty - 1/2) V_dc over the step
  switching,  ///< sine-triangle PWM, crossing instants resolved inside the step
};

/// The circuit elements attach() adds (owned by the Circuit, then the Simulation).
struct InverterHandles {
  BridgeBranch* bridge = nullptr;            ///< bridge + R_f, L_f
  emt::ImpedanceLoad<3>* capacitor = nullptr;
  emt::ImpedanceLoad<3>* damping = nullptr;  ///< null when r_d = 0
  emt::LineSection<3>* grid_inductor = nullptr;
  emt::Nodes<3> filter_nodes{};              ///< capacitor (filter) nodes
  emt::NodeIndex capacitor_star = emt::kGround;
  emt::Nodes<3> damping_nodes{emt::kGround, emt::kGround, emt::kGround};  ///< between R_d and C_f
  emt::Nodes<3> lv_terminal{};               ///< after L_g (the transformer's LV side)
};

class GridFormingInverter {
 public:
  GridFormingInverter(const InverterParams& params, double emt_step_s);

  /// Adds the bridge, LCL filter and their nodes between the bridge and lv_terminal.
  const InverterHandles& attach(emt::Circuit& circuit, const std::string& name, const emt::Nodes<3>& lv_terminal);

  /// Before the step that starts at t_s (a multiple of the EMT step): bridge volt-seconds.
  void before_step(double t_s);
  /// After the step: on a sample instant, measure and update the controllers.
  void after_step(const emt::Simulation& sim);

  /// Agent commands, held from the present time on (see reference_angle.hpp).
  void set_references(double omega_rad_s, double v_peak_v, double delta_rad);
  /// Negative-sequence voltage the capacitor should add, as V2/V1 at the filter capacitor
  /// (phasors x = Re(X exp(j omega t))); 0 (the default): a balanced reference. In the
  /// reference frame it is v* = V (1 + conj(u) exp(-j 2 theta)), with the capacitor
  /// current it needs fed forward (C_f dv*/dt).
  void set_unbalance_reference(std::complex<double> v2_per_v1) { unbalance_ref_ = v2_per_v1; }
  /// Open loop: bridge voltage = m_peak V_dc / 2 at the reference angle (tests, studies).
  void set_open_loop_modulation(double m_peak);
  void set_closed_loop() { open_loop_ = false; }
  void set_model(BridgeModel model) { model_ = model; }
  BridgeModel model() const { return model_; }

  /// All controller states zero, references (omega_nom, 0 V, 0 rad): a black start.
  /// Use with Simulation::initialize_zero_state().
  void initialize_zero();
  /// Balanced sinusoidal steady state at t = 0 at nominal frequency: the filter
  /// capacitor at v_peak_v / delta_rad, grid-side current phasor i_grid_peak_a (phase a,
  /// x(t) = Re(X exp(j omega t))). Sets the references, the controller and meter states
  /// and the bridge phasor; then write_node_phasors() fills the inverter's nodes for
  /// Simulation::initialize_from_phasors().
  void initialize_steady_state(double v_peak_v, double delta_rad, std::complex<double> i_grid_peak_a);
  void write_node_phasors(std::span<std::complex<double>> node_voltage_v) const;

  const Measurements& measurements() const { return meter_.value(); }
  const InverterHandles& handles() const { return h_; }
  const InnerLoops& loops() const { return loops_; }
  const InverterParams& params() const { return p_; }
  int control_sample_steps() const { return sample_steps_; }
  double emt_step_s() const { return step_s_; }
  /// Modulation (bridge voltage / (V_dc / 2)) held over the present interval.
  const emt::Vec<3>& modulation() const { return m_abc_; }

 private:
  void control_sample(const emt::Simulation& sim);
  void set_modulation(Vec2 e_dq, double theta_rad);

  InverterParams p_;
  double step_s_;
  int sample_steps_;
  double sample_s_;
  TriangleCarrier carrier_;
  ReferenceAngle ref_;
  InnerLoops loops_;
  PccMeter meter_;
  InverterHandles h_{};
  BridgeModel model_ = BridgeModel::averaged;
  bool open_loop_ = false;
  double open_loop_m_ = 0.0;
  double v_ref_peak_v_ = 0.0;
  std::complex<double> unbalance_ref_{};
  double t_now_s_ = 0.0;
  emt::Vec<3> m_abc_ = emt::Vec<3>::Zero();
  // Steady-state phasors kept for write_node_phasors.
  std::complex<double> v_c_init_{}, v_lv_init_{}, v_d_init_{};
};

}  // namespace nmg::inverter
