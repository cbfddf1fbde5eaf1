#include "nmg/inverter/pcc_meter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "nmg/inverter/dq_transform.hpp"

namespace nmg::inverter {

PccMeter::PccMeter(const MeasurementParams& p, const RatingBase& rating, double sample_s)
    : sample_s_(sample_s),
      omega_nom_rad_s_(rating.omega_rad_s()),
      kp_(2.0 * p.pll_damping * p.pll_natural_rad_s),
      ki_(p.pll_natural_rad_s * p.pll_natural_rad_s),
      v_min_v_(p.pll_min_v_pu * rating.v_peak_v()),
      p_filter_(p.pq_filter_rad_s, sample_s),
      q_filter_(p.pq_filter_rad_s, sample_s),
      v_filter_(p.v_filter_rad_s, sample_s),
      omega_filter_(p.v_filter_rad_s, sample_s),
      p_notch_(p.unbalance_notch_hz, p.unbalance_notch_quality, sample_s),
      q_notch_(p_notch_),
      v_notch_(p_notch_),
      pll_error_notch_(p_notch_) {
  set_steady({0.0, 0.0, 0.0, omega_nom_rad_s_, rating.frequency_hz, 0.0});
}

void PccMeter::sample(const emt::Vec<3>& v_abc, const emt::Vec<3>& i_abc, double nominal_angle_rad) {
  const Vec2 v = clarke(v_abc);
  const Vec2 i = clarke(i_abc);
  m_.p_w = p_filter_.step(p_notch_.step(1.5 * (v.x * i.x + v.y * i.y)));
  m_.q_var = q_filter_.step(q_notch_.step(1.5 * (v.y * i.x - v.x * i.y)));
  const double v_mag = v.norm();
  m_.v_peak_v = v_filter_.step(v_notch_.step(v_mag));

  // PLL: q component in the PLL frame, normalized.
  const double angle = pll_offset_rad_ + nominal_angle_rad;
  const double q = -v.x * std::sin(angle) + v.y * std::cos(angle);
  const double error = pll_error_notch_.step(q / std::max(v_mag, v_min_v_));
  const double omega_dev = kp_ * error + pll_integral_rad_s_;
  pll_integral_rad_s_ += ki_ * sample_s_ * error;
  pll_offset_rad_ = wrap_to_pi(pll_offset_rad_ + omega_dev * sample_s_);

  m_.omega_rad_s = omega_filter_.step(omega_nom_rad_s_ + omega_dev);
  m_.frequency_hz = m_.omega_rad_s / (2.0 * std::numbers::pi);
  m_.theta_rad = pll_offset_rad_;
}

void PccMeter::set_steady(const Measurements& m) {
  m_ = m;
  p_filter_.reset(m.p_w);
  q_filter_.reset(m.q_var);
  v_filter_.reset(m.v_peak_v);
  omega_filter_.reset(m.omega_rad_s);
  p_notch_.reset(m.p_w);
  q_notch_.reset(m.q_var);
  v_notch_.reset(m.v_peak_v);
  pll_error_notch_.reset(0.0);
  m_.frequency_hz = m.omega_rad_s / (2.0 * std::numbers::pi);
  pll_offset_rad_ = wrap_to_pi(m.theta_rad);
  pll_integral_rad_s_ = m.omega_rad_s - omega_nom_rad_s_;
}

}  // namespace nmg::inverter
