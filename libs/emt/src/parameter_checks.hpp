#pragma once
// Parameter checks of components. The message is built only on failure, so a check on
// a path that may run inside the time loop (a tap change) never allocates.

#include <cmath>
#include <stdexcept>
#include <string>

namespace nmg::emt::detail {

inline void require(bool ok, const std::string& component, const char* what) {
  if (!ok) throw std::invalid_argument(component + ": " + what);
}

inline void require_positive(double value, const std::string& component, const char* what) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(component + ": " + what + " must be finite and > 0, got " + std::to_string(value));
  }
}

}  // namespace nmg::emt::detail
