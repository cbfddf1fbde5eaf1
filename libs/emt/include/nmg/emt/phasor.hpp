#pragma once
// Phasors at the fundamental frequency: the view used to start a run in sinusoidal
// steady state, and the DFT that extracts a fundamental phasor from samples.
// Convention everywhere: x(t) = Re(X exp(j omega t)), X a peak-value phasor.

#include <complex>
#include <span>

#include "nmg/emt/types.hpp"

namespace nmg::emt {

/// Complex node voltages (peak, volts) indexed like the nodes; ground reads 0.
class PhasorView {
 public:
  explicit PhasorView(std::span<const std::complex<double>> node_voltage_v) : v_(node_voltage_v) {}
  std::complex<double> operator[](NodeIndex n) const { return n == kGround ? 0.0 : v_[static_cast<std::size_t>(n)]; }

  template <int N>
  CVec<N> branch_voltage(const Nodes<N>& from, const Nodes<N>& to) const {
    CVec<N> v;
    for (int k = 0; k < N; ++k) v[k] = (*this)[from[k]] - (*this)[to[k]];
    return v;
  }

 private:
  std::span<const std::complex<double>> v_;
};

/// Fundamental phasor X of uniformly spaced samples x_k = x(t0 + k h) by a DFT over the
/// window N h, which must hold a whole number of cycles (else std::invalid_argument):
/// X = (2/N) sum_k x_k exp(-j omega t_k). Exact for a sinusoid plus harmonics and DC.
std::complex<double> fundamental_phasor(std::span<const double> samples, double first_sample_time_s, double step_s,
                                        double frequency_hz);

}  // namespace nmg::emt
