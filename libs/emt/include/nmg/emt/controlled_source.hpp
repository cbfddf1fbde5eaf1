#pragma once
// Sources whose value is set from outside between steps, without restamping the matrix.
//
// Kind::voltage imposes v(pos) - v(neg) = e - r i with MNA extra unknowns (the source
// currents i), so r may be zero: an ideal source, e.g. the averaged or switched bridge
// voltage of an inverter. Kind::current injects i into pos (out of neg) through the
// right-hand side only. Either way set_value() before step() is all a controller does.

#include <complex>

#include "nmg/emt/component.hpp"

namespace nmg::emt {

enum class SourceKind { voltage, current };

template <int N>
class ControlledSource : public ComponentImpl<ControlledSource<N>> {
 public:
  ControlledSource(std::string name, SourceKind kind, Nodes<N> pos, Nodes<N> neg, double series_r_ohm = 0.0);

  int extra_unknown_count() const override { return kind_ == SourceKind::voltage ? N : 0; }
  void prepare(const PrepareContext& ctx) override;
  void stamp_matrix(MatrixStamper& m) const override;
  bool has_sources() const override { return true; }
  void stamp_sources(RhsView rhs, double t_next_s) const override;
  void stamp_history(RhsView) const override {}
  void set_next_step_rule(IntegrationRule) override {}
  void update(SolutionView x) override;
  void initialize_from_phasors(const PhasorView&, double) override {}
  void reset_state() override {}

  /// Volts (voltage kind) or amperes (current kind), used from the next step on.
  void set_value(const Vec<N>& value) { value_ = value; }
  const Vec<N>& value() const { return value_; }
  /// Current delivered out of the pos terminals into the network after the last step.
  const Vec<N>& current_a() const { return i_a_; }
  /// Terminal voltage v(pos) - v(neg) after the last step.
  const Vec<N>& voltage_v() const { return v_v_; }
  SourceKind kind() const { return kind_; }

 protected:
  /// Hook for sources with a waveform: the value for the step ending at t_next_s.
  virtual Vec<N> value_at(double /*t_next_s*/) const { return value_; }

 private:
  SourceKind kind_;
  Nodes<N> pos_, neg_;
  double series_r_ohm_;
  Nodes<N> current_unknowns_{};
  Vec<N> value_ = Vec<N>::Zero();
  Vec<N> i_a_ = Vec<N>::Zero();
  Vec<N> v_v_ = Vec<N>::Zero();
};

/// Ideal (or Thevenin, with series_r_ohm) sinusoidal voltage source
/// e_k(t) = Re(E_k exp(j omega t)), E_k peak phasors.
template <int N>
class SinusoidalVoltageSource final : public ControlledSource<N> {
 public:
  SinusoidalVoltageSource(std::string name, Nodes<N> pos, Nodes<N> neg, const CVec<N>& e_peak_v, double frequency_hz,
                          double series_r_ohm = 0.0);
  const CVec<N>& phasor_v() const { return e_peak_v_; }
  double omega_rad_s() const { return omega_rad_s_; }

 protected:
  Vec<N> value_at(double t_next_s) const override;

 private:
  CVec<N> e_peak_v_;
  double omega_rad_s_;
};

/// Peak phase-to-neutral phasors of a balanced positive-sequence set.
CVec<3> balanced_phasors(double v_ll_rms, double angle_a_rad);

}  // namespace nmg::emt
