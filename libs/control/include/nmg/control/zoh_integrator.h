#pragma once
// Exact zero-order-hold discretization of the scalar ODE x' = u - lambda x
// with u and lambda held over the step. Every integrator of the control laws
// has this form once the sampled inputs (measurements, neighbour samples) are
// held, so one helper serves them all; see docs/control.md, "Discretization".

namespace nmg::control {

// x(t + h) for x' = u - lambda x, lambda >= 0. lambda = 0 is the pure
// integrator x + h u (exact too for a held input).
double zoh_first_order_step(double x, double u, double lambda_per_s, double h_s);

}  // namespace nmg::control
