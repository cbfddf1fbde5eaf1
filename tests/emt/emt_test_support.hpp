#pragma once
// Helpers shared by the EMT tests: error bounds of the trapezoidal rule and sampling.

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <string>
#include <numbers>
#include <vector>

#include "nmg/emt/simulation.hpp"

namespace nmg::emt::test {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kF60 = 60.0;
inline constexpr double kW60 = 2.0 * kPi * kF60;
/// A step with exactly 800 samples per 60 Hz cycle, so that DFT windows are whole cycles.
inline constexpr double kStep800 = 1.0 / (kF60 * 800.0);

/// Relative error of the trapezoidal rule on a mode of angular frequency omega (or a
/// decay 1/tau) at step h: it maps j omega to j (2/h) tan(omega h / 2), an error of
/// (omega h)^2 / 12 to leading order, per unit of the response.
inline double trapezoidal_relative_error(double omega_h) { return omega_h * omega_h / 12.0; }

/// Runs steps and records f(sim) after each, returning the samples.
template <class F>
std::vector<double> record(Simulation& sim, int steps, F&& f) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    sim.step();
    out.push_back(f(sim));
  }
  return out;
}

/// Amplitude A of a step-to-step oscillation A (-1)^n riding on the samples x[first..]:
/// the largest |x(n) - (x(n-1) + x(n+1))/2| / 2. On a smooth waveform it is x'' h^2 / 4.
inline double alternating_amplitude(const std::vector<double>& x, std::size_t first) {
  double a = 0.0;
  for (std::size_t n = std::max<std::size_t>(first, 1); n + 1 < x.size(); ++n) {
    a = std::max(a, std::abs(x[n] - 0.5 * (x[n - 1] + x[n + 1])) / 2.0);
  }
  return a;
}

/// How many times the step-to-step difference of x[first..] changes sign.
inline int difference_sign_changes(const std::vector<double>& x, std::size_t first) {
  int changes = 0;
  for (std::size_t n = std::max<std::size_t>(first, 1); n + 1 < x.size(); ++n) {
    if ((x[n] - x[n - 1]) * (x[n + 1] - x[n]) < 0.0) ++changes;
  }
  return changes;
}

/// Prints a measured error next to its tolerance, so that test logs carry the numbers.
inline void report(const std::string& what, double measured, double tolerance) {
  std::cout << "[ measured ] " << what << ": " << measured << " (tolerance " << tolerance << ")\n";
}

inline double rel_error(std::complex<double> got, std::complex<double> want) { return std::abs(got - want) / std::abs(want); }

}  // namespace nmg::emt::test
