#pragma once
// Helpers shared by the EMT tests: error bounds of the trapezoidal rule and sampling.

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

/// Prints a measured error next to its tolerance, so that test logs carry the numbers.
inline void report(const std::string& what, double measured, double tolerance) {
  std::cout << "[ measured ] " << what << ": " << measured << " (tolerance " << tolerance << ")\n";
}

inline double rel_error(std::complex<double> got, std::complex<double> want) { return std::abs(got - want) / std::abs(want); }

}  // namespace nmg::emt::test
