#include "nmg/inverter/inner_loops.hpp"

namespace nmg::inverter {

namespace {
DqPiGains pi_gains(double k_p, double integral_zero_rad_s) {
  // Back-calculation at the PI's own integral time: k_aw = k_i / k_p.
  return {k_p, k_p * integral_zero_rad_s, integral_zero_rad_s};
}
}  // namespace

InnerLoops::InnerLoops(const InverterParams& p, double sample_s)
    : l_f_h_(p.filter_si().l_f_h),
      c_f_f_(p.filter_si().c_f_f),
      feedforward_(p.control.grid_current_feedforward),
      i_limit_a_(p.control.current_limit_pu * p.rating.i_peak_a()),
      e_limit_v_(p.control.modulation_limit * 0.5 * p.v_dc_v),
      voltage_pi_(pi_gains(p.control.voltage_bandwidth_rad_s * c_f_f_, p.control.voltage_integral_zero_rad_s), sample_s),
      current_pi_(pi_gains(p.control.current_bandwidth_rad_s * l_f_h_, p.control.current_integral_zero_rad_s), sample_s),
      k_neg_(p.control.negative_sequence_gain * p.control.voltage_bandwidth_rad_s * c_f_f_) {
  if (k_neg_ > 0.0) {
    const double two_f_hz = 2.0 * p.rating.frequency_hz;
    neg_notch_d_ = NotchFilter(two_f_hz, p.control.negative_sequence_quality, sample_s);
    neg_notch_q_ = NotchFilter(two_f_hz, p.control.negative_sequence_quality, sample_s);
  }
}

Vec2 InnerLoops::negative_sequence_term(Vec2 v_error) {
  if (k_neg_ <= 0.0) return {};
  return Vec2{v_error.x - neg_notch_d_.step(v_error.x), v_error.y - neg_notch_q_.step(v_error.y)} * k_neg_;
}

Vec2 InnerLoops::voltage_feedforward(const FilterSignals& s, double omega_rad_s) const {
  const double wc = omega_rad_s * c_f_f_;
  return s.i_g * feedforward_ + Vec2{-wc * s.v_c.y, wc * s.v_c.x};
}

Vec2 InnerLoops::current_feedforward(const FilterSignals& s, double omega_rad_s) const {
  const double wl = omega_rad_s * l_f_h_;
  return s.v_c + Vec2{-wl * s.i_f.y, wl * s.i_f.x};
}

Vec2 InnerLoops::step(Vec2 v_ref, const FilterSignals& s, double omega_rad_s, Vec2 v_ref_rate) {
  const Vec2 v_error = v_ref - s.v_c;
  const Vec2 feedforward = voltage_feedforward(s, omega_rad_s) + v_ref_rate * c_f_f_ + negative_sequence_term(v_error);
  i_ref_ = voltage_pi_.step(v_error, feedforward, i_limit_a_);
  return current_pi_.step(i_ref_ - s.i_f, current_feedforward(s, omega_rad_s), e_limit_v_);
}

void InnerLoops::set_steady(const FilterSignals& s, Vec2 e_dq, double omega_rad_s) {
  i_ref_ = s.i_f;
  neg_notch_d_.reset(0.0);  // zero error in this state
  neg_notch_q_.reset(0.0);
  voltage_pi_.set_integral(s.i_f - voltage_feedforward(s, omega_rad_s));
  current_pi_.set_integral(e_dq - current_feedforward(s, omega_rad_s));
}

}  // namespace nmg::inverter
