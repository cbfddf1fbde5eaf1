#pragma once
// The rule a step integrates the storage elements with.
//
// Every step is trapezoidal except the one across a topology change under critical
// damping adjustment (CDA; Marti & Lin, IEEE Trans. Power Systems 4(2), 1989): it is
// taken as two backward-Euler half steps, whose damping kills the step-to-step
// oscillation the trapezoidal rule leaves after a discontinuity. Backward Euler at h/2
// has the same companion conductances as the trapezoidal rule at h (C/(h/2) = 2C/h,
// (h/2)/L = h/2L, (R + L/(h/2))^-1 = (R + 2L/h)^-1), so switching rule never changes
// the matrix: only the history terms (and a source term that carries a volt-second
// integral) differ, each computed from the element's present state (v, i).

namespace nmg::emt {

enum class IntegrationRule {
  trapezoidal,              ///< step h
  backward_euler_half_step, ///< step h/2
};

}  // namespace nmg::emt
