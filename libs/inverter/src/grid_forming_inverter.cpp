#include "nmg/inverter/grid_forming_inverter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nmg::inverter {

using emt::Vec;

namespace {
int whole_steps(double period_s, double step_s) {
  return std::max(1, static_cast<int>(std::llround(period_s / step_s)));
}

emt::PhaseImpedance capacitance_only(double c_f) { return {emt::PhaseImpedance::kAbsent, emt::PhaseImpedance::kAbsent, c_f}; }
emt::PhaseImpedance resistance_only(double r_ohm) { return {r_ohm, emt::PhaseImpedance::kAbsent, 0.0}; }

Vec2 frame_vector(const Vec<3>& abc, double c, double s) { return to_frame(clarke(abc), c, s); }

// Balanced phasor set of phase-a phasor x.
emt::CVec<3> balanced(std::complex<double> x) {
  const std::complex<double> a = std::polar(1.0, -2.0 * std::numbers::pi / 3.0);
  return {x, x * a, x * a * a};
}
}  // namespace

GridFormingInverter::GridFormingInverter(const InverterParams& params, double emt_step_s)
    : p_((params.validate(), params)),
      step_s_(emt_step_s),
      sample_steps_(whole_steps(params.control.sample_period_s, emt_step_s)),
      sample_s_(sample_steps_ * emt_step_s),
      carrier_(params.pwm.carrier_hz),
      ref_(params.rating.omega_rad_s()),
      loops_(params, sample_s_),
      meter_(params.measurement, params.rating, sample_s_) {
  if (!(std::isfinite(emt_step_s) && emt_step_s > 0.0)) throw std::invalid_argument("GridFormingInverter: emt_step_s must be > 0");
}

const InverterHandles& GridFormingInverter::attach(emt::Circuit& c, const std::string& name,
                                                   const emt::Nodes<3>& lv_terminal) {
  if (h_.bridge != nullptr) throw std::logic_error("GridFormingInverter '" + name + "': already attached");
  const LclFilterSi f = p_.filter_si();
  h_.lv_terminal = lv_terminal;
  h_.filter_nodes = c.add_three_phase_bus(name + ".filter");
  h_.capacitor_star = c.add_node(name + ".cf_star");
  h_.bridge = &c.add<BridgeBranch>(name + ".bridge", h_.filter_nodes, f.r_f_ohm, f.l_f_h, step_s_);
  emt::Nodes<3> cap_top = h_.filter_nodes;
  if (f.r_d_ohm > 0.0) {
    h_.damping_nodes = c.add_three_phase_bus(name + ".rd");
    h_.damping = &c.add<emt::ImpedanceLoad<3>>(name + ".rd", emt::BranchTerminals<3>{h_.filter_nodes, h_.damping_nodes},
                                               std::array<emt::PhaseImpedance, 3>{resistance_only(f.r_d_ohm),
                                                                                  resistance_only(f.r_d_ohm),
                                                                                  resistance_only(f.r_d_ohm)});
    cap_top = h_.damping_nodes;
  }
  h_.capacitor = &c.add<emt::ImpedanceLoad<3>>(
      name + ".cf", emt::wye_terminals<3>(cap_top, h_.capacitor_star),
      std::array<emt::PhaseImpedance, 3>{capacitance_only(f.c_f_f), capacitance_only(f.c_f_f), capacitance_only(f.c_f_f)});
  emt::LineParameters<3> lg;
  lg.r_ohm = f.r_g_ohm * emt::Mat<3>::Identity();
  lg.l_h = f.l_g_h * emt::Mat<3>::Identity();
  h_.grid_inductor = &c.add<emt::LineSection<3>>(name + ".lg", h_.filter_nodes, lv_terminal, lg);
  return h_;
}

void GridFormingInverter::before_step(double t_s) {
  const double step_index = std::round(t_s / step_s_);
  const double half_v_dc = 0.5 * p_.v_dc_v;
  Vec<3> e;
  if (model_ == BridgeModel::averaged) {
    for (int k = 0; k < 3; ++k) e[k] = std::clamp(m_abc_[k], -1.0, 1.0) * half_v_dc;
  } else {
    // The step located on the carrier once for the three legs: before_step was 4.6 % of the
    // plant's switching step (perf), mostly these divisions done per leg.
    const TriangleCarrier::Step step = carrier_.locate(step_index * step_s_, (step_index + 1.0) * step_s_);
    for (int k = 0; k < 3; ++k) e[k] = (2.0 * carrier_.on_fraction(m_abc_[k], step) - 1.0) * half_v_dc;
  }
  h_.bridge->set_step_average_voltage(e);
}

void GridFormingInverter::after_step(const emt::Simulation& sim) {
  t_now_s_ = sim.time_s();
  if (sim.step_index() % sample_steps_ == 0) control_sample(sim);
}

void GridFormingInverter::control_sample(const emt::Simulation& sim) {
  const double t = t_now_s_;
  const double theta = ref_.angle_rad(t);
  const double c = std::cos(theta), s = std::sin(theta);
  Vec<3> v_c, v_lv;
  for (int k = 0; k < 3; ++k) {
    v_c[k] = sim.node_voltage_v(h_.filter_nodes[static_cast<std::size_t>(k)]);
    v_lv[k] = sim.node_voltage_v(h_.lv_terminal[static_cast<std::size_t>(k)]);
  }
  const Vec<3>& i_g = h_.grid_inductor->series_current_a();
  meter_.sample(p_.pcc == PccPoint::filter_capacitor ? v_c : v_lv, i_g, ref_.nominal_angle_rad(t));

  Vec2 e_dq;
  if (open_loop_) {
    e_dq = {open_loop_m_ * 0.5 * p_.v_dc_v, 0.0};
  } else {
    const FilterSignals sig{frame_vector(v_c, c, s), frame_vector(h_.bridge->current_a(), c, s), frame_vector(i_g, c, s)};
    // The negative-sequence part of v* turns at -2 omega in this frame.
    std::complex<double> neg{}, neg_rate{};
    if (unbalance_ref_ != std::complex<double>{}) {
      neg = v_ref_peak_v_ * std::conj(unbalance_ref_) * std::polar(1.0, -2.0 * theta);
      neg_rate = neg * std::complex<double>(0.0, -2.0 * ref_.omega_rad_s());
    }
    e_dq = loops_.step({v_ref_peak_v_ + neg.real(), neg.imag()}, sig, ref_.omega_rad_s(),
                       {neg_rate.real(), neg_rate.imag()});
  }
  set_modulation(e_dq, theta);
}

void GridFormingInverter::set_modulation(Vec2 e_dq, double theta_rad) {
  // Centre of the hold interval: the held staircase then has no phase lag at the
  // fundamental (its residual is the ZOH sinc, (omega T)^2 / 24 in magnitude).
  const double theta_mid = theta_rad + 0.5 * ref_.omega_rad_s() * sample_s_;
  const Vec2 e_ab = from_frame(e_dq, std::cos(theta_mid), std::sin(theta_mid));
  m_abc_ = inverse_clarke(e_ab) / (0.5 * p_.v_dc_v);
}

void GridFormingInverter::set_references(double omega_rad_s, double v_peak_v, double delta_rad) {
  ref_.set(omega_rad_s, delta_rad, t_now_s_);
  v_ref_peak_v_ = v_peak_v;
}

void GridFormingInverter::set_open_loop_modulation(double m_peak) {
  open_loop_ = true;
  open_loop_m_ = m_peak;
}

void GridFormingInverter::initialize_zero() {
  t_now_s_ = 0.0;
  ref_.set(ref_.omega_nom_rad_s(), 0.0, 0.0);
  v_ref_peak_v_ = 0.0;
  loops_ = InnerLoops(p_, sample_s_);
  meter_ = PccMeter(p_.measurement, p_.rating, sample_s_);
  m_abc_.setZero();
  v_c_init_ = v_lv_init_ = v_d_init_ = 0.0;
  if (h_.bridge != nullptr) h_.bridge->set_initial_bridge_phasor(emt::CVec<3>::Zero());
}

void GridFormingInverter::initialize_steady_state(double v_peak_v, double delta_rad, std::complex<double> i_grid_peak_a) {
  if (h_.bridge == nullptr) throw std::logic_error("GridFormingInverter: attach before initialize_steady_state");
  using C = std::complex<double>;
  const LclFilterSi f = p_.filter_si();
  const double w = p_.rating.omega_rad_s();
  const C j(0.0, 1.0);
  t_now_s_ = 0.0;
  ref_.set(w, delta_rad, 0.0);
  v_ref_peak_v_ = v_peak_v;

  v_c_init_ = std::polar(v_peak_v, delta_rad);
  const C z_cap = f.r_d_ohm + 1.0 / (j * w * f.c_f_f);
  const C i_cap = v_c_init_ / z_cap;
  v_d_init_ = v_c_init_ - f.r_d_ohm * i_cap;
  const C i_f = i_grid_peak_a + i_cap;
  const C e = v_c_init_ + C(f.r_f_ohm, w * f.l_f_h) * i_f;
  v_lv_init_ = v_c_init_ - C(f.r_g_ohm, w * f.l_g_h) * i_grid_peak_a;
  h_.bridge->set_initial_bridge_phasor(balanced(e));

  // In the frame at delta (theta_ref(0)) a phasor X reads X exp(-j delta) as d + j q.
  const C rot = std::polar(1.0, -delta_rad);
  auto dq = [&](C x) { return Vec2{(x * rot).real(), (x * rot).imag()}; };
  const FilterSignals sig{dq(v_c_init_), dq(i_f), dq(i_grid_peak_a)};
  loops_ = InnerLoops(p_, sample_s_);
  loops_.set_steady(sig, dq(e), w);
  set_modulation(dq(e), ref_.angle_rad(0.0));

  const C v_pcc = p_.pcc == PccPoint::filter_capacitor ? v_c_init_ : v_lv_init_;
  const C s = 1.5 * v_pcc * std::conj(i_grid_peak_a);
  meter_ = PccMeter(p_.measurement, p_.rating, sample_s_);
  meter_.set_steady({s.real(), s.imag(), std::abs(v_pcc), w, p_.rating.frequency_hz, std::arg(v_pcc)});
}

void GridFormingInverter::write_node_phasors(std::span<std::complex<double>> node_voltage_v) const {
  auto put = [&](const emt::Nodes<3>& nodes, std::complex<double> x) {
    const emt::CVec<3> set = balanced(x);
    for (int k = 0; k < 3; ++k) node_voltage_v[static_cast<std::size_t>(nodes[static_cast<std::size_t>(k)])] = set[k];
  };
  put(h_.filter_nodes, v_c_init_);
  put(h_.lv_terminal, v_lv_init_);
  if (h_.damping != nullptr) put(h_.damping_nodes, v_d_init_);
  node_voltage_v[static_cast<std::size_t>(h_.capacitor_star)] = 0.0;
}

}  // namespace nmg::inverter
