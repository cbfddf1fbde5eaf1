#include "nmg/control/zoh_integrator.h"

#include <cmath>

namespace nmg::control {

double zoh_first_order_step(double x, double u, double lambda_per_s, double h_s) {
  // x(h) = x + h * phi(lambda h) * (u - lambda x), phi(z) = (1 - e^-z) / z,
  // written with expm1 so that small lambda h loses no digits.
  const double z = lambda_per_s * h_s;
  const double phi = (z == 0.0) ? 1.0 : -std::expm1(-z) / z;
  return x + h_s * phi * (u - lambda_per_s * x);
}

}  // namespace nmg::control
