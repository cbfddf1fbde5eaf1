#include "nmg/inverter/inverter_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace nmg::inverter {

double RatingBase::v_peak_v() const { return v_ll_rms * std::sqrt(2.0 / 3.0); }
double RatingBase::i_peak_a() const { return rated_va / (1.5 * v_peak_v()); }
double RatingBase::z_ohm() const { return v_peak_v() / i_peak_a(); }
double RatingBase::l_h() const { return z_ohm() / omega_rad_s(); }
double RatingBase::c_f() const { return 1.0 / (omega_rad_s() * z_ohm()); }

LclFilterSi InverterParams::filter_si() const {
  const double z = rating.z_ohm();
  return {filter.l_f * rating.l_h(), filter.r_f * z, filter.c_f * rating.c_f(),
          filter.r_d * z,            filter.l_g * rating.l_h(), filter.r_g * z};
}

namespace {
void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("InverterParams.") + field + ": " + what);
}
void require_positive(double v, const char* field) { require(std::isfinite(v) && v > 0.0, field, "must be > 0"); }
void require_non_negative(double v, const char* field) { require(std::isfinite(v) && v >= 0.0, field, "must be >= 0"); }
}  // namespace

void InverterParams::validate() const {
  require_positive(rating.rated_va, "rating.rated_va");
  require_positive(rating.v_ll_rms, "rating.v_ll_rms");
  require_positive(rating.frequency_hz, "rating.frequency_hz");
  require_positive(v_dc_v, "v_dc_v");
  require_positive(filter.l_f, "filter.l_f");
  require_non_negative(filter.r_f, "filter.r_f");
  require_positive(filter.c_f, "filter.c_f");
  require_non_negative(filter.r_d, "filter.r_d");
  require_positive(filter.l_g, "filter.l_g");
  require_non_negative(filter.r_g, "filter.r_g");
  require_positive(pwm.carrier_hz, "pwm.carrier_hz");
  require_positive(control.sample_period_s, "control.sample_period_s");
  require_positive(control.current_bandwidth_rad_s, "control.current_bandwidth_rad_s");
  require_non_negative(control.current_integral_zero_rad_s, "control.current_integral_zero_rad_s");
  require_positive(control.voltage_bandwidth_rad_s, "control.voltage_bandwidth_rad_s");
  require_non_negative(control.voltage_integral_zero_rad_s, "control.voltage_integral_zero_rad_s");
  require_non_negative(control.grid_current_feedforward, "control.grid_current_feedforward");
  require_positive(control.current_limit_pu, "control.current_limit_pu");
  require(control.modulation_limit > 0.0 && control.modulation_limit <= 1.0, "control.modulation_limit",
          "must be in (0, 1]");
  require_non_negative(control.negative_sequence_gain, "control.negative_sequence_gain");
  require_positive(control.negative_sequence_quality, "control.negative_sequence_quality");
  require_positive(measurement.pq_filter_rad_s, "measurement.pq_filter_rad_s");
  require_positive(measurement.v_filter_rad_s, "measurement.v_filter_rad_s");
  require_positive(measurement.pll_natural_rad_s, "measurement.pll_natural_rad_s");
  require_positive(measurement.pll_damping, "measurement.pll_damping");
  require_positive(measurement.pll_min_v_pu, "measurement.pll_min_v_pu");
  require_positive(measurement.unbalance_notch_quality, "measurement.unbalance_notch_quality");
  require(measurement.unbalance_notch_hz >= 0.0, "measurement.unbalance_notch_hz", "must be >= 0 (0: off)");
}

}  // namespace nmg::inverter
