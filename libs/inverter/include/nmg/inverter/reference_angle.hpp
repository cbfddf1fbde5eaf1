#pragma once
// The angle of the formed voltage from the agent's commands, held between ticks:
//   theta_ref(t) = delta_cmd + (omega_cmd - omega_nom) (t - t_cmd) + omega_nom t,
// where (omega_cmd, delta_cmd) arrived at t_cmd. The agent's delta is its phase state at
// the tick and omega_cmd = omega* + d delta/dt over the coming period (docs/control.md),
// so ramping at omega_cmd meets the next delta exactly. The offset against the
// nominal-frequency frame stays small; omega_nom t is reduced modulo 2 pi on its own.

namespace nmg::inverter {

class ReferenceAngle {
 public:
  explicit ReferenceAngle(double omega_nom_rad_s) : omega_nom_rad_s_(omega_nom_rad_s), omega_rad_s_(omega_nom_rad_s) {}

  /// Commands held from t_s on.
  void set(double omega_rad_s, double delta_rad, double t_s);
  /// theta_ref - omega_nom t at t (not wrapped).
  double offset_rad(double t_s) const { return delta_rad_ + (omega_rad_s_ - omega_nom_rad_s_) * (t_s - t_cmd_s_); }
  /// theta_ref(t) in (-pi, pi].
  double angle_rad(double t_s) const;
  /// omega_nom t in (-pi, pi].
  double nominal_angle_rad(double t_s) const;
  double omega_rad_s() const { return omega_rad_s_; }
  double omega_nom_rad_s() const { return omega_nom_rad_s_; }

 private:
  double omega_nom_rad_s_;
  double omega_rad_s_;
  double delta_rad_ = 0.0;
  double t_cmd_s_ = 0.0;
};

}  // namespace nmg::inverter
