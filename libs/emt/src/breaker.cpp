#include "nmg/emt/breaker.hpp"

#include <stdexcept>
#include <utility>

#include "parameter_checks.hpp"

namespace nmg::emt {

void Switch::set_closed(bool closed) {
  if (closed == closed_) return;
  this->closed_ = closed;
  on_state_change();
  request_restamp(RestampCause::topology_change);
}

template <int N>
Breaker<N>::Breaker(std::string name, Nodes<N> a, Nodes<N> b, bool closed, BreakerParameters p)
    : ComponentImpl<Breaker<N>, Switch>(std::move(name)), a_(a), b_(b), p_(p) {
  detail::require_positive(p.closed_r_ohm, this->name(), "closed_r_ohm");
  detail::require_positive(p.open_r_ohm, this->name(), "open_r_ohm");
  detail::require(p.open_r_ohm > p.closed_r_ohm, this->name(), "open_r_ohm must exceed closed_r_ohm");
  this->closed_ = closed;
  on_state_change();
}

template <int N>
void Breaker<N>::set_closed_r_ohm(double r_ohm) {
  detail::require_positive(r_ohm, this->name(), "closed_r_ohm");
  detail::require(p_.open_r_ohm > r_ohm, this->name(), "open_r_ohm must exceed closed_r_ohm");
  if (this->closed_) throw std::logic_error(this->name() + ": closed resistance changed while closed");
  p_.closed_r_ohm = r_ohm;
}

template <int N>
void Breaker<N>::on_state_change() {
  g_s_ = 1.0 / (this->closed_ ? p_.closed_r_ohm : p_.open_r_ohm);
}

template <int N>
void Breaker<N>::stamp_matrix(MatrixStamper& m) const {
  // Pole by pole: the poles are not coupled, so no off-diagonal pattern entries.
  for (std::size_t k = 0; k < N; ++k) stamp_branch_conductance<1>(m, {a_[k]}, {b_[k]}, Mat<1>::Constant(g_s_));
}

template <int N>
void Breaker<N>::update(SolutionView x) {
  i_a_ = g_s_ * branch_voltage<N>(x, a_, b_);
}

template <int N>
void Breaker<N>::initialize_from_phasors(const PhasorView& v, double) {
  i_a_ = g_s_ * v.branch_voltage<N>(a_, b_).real();
}

template class Breaker<1>;
template class Breaker<2>;
template class Breaker<3>;

}  // namespace nmg::emt
