#include "nmg/emt/basic_elements.hpp"

#include <utility>

#include "parameter_checks.hpp"

namespace nmg::emt {

namespace {
Mat<1> scalar(double x) { return Mat<1>::Constant(x); }
Vec<1> scalar_vec(double x) { return Vec<1>::Constant(x); }
}  // namespace

Resistor::Resistor(std::string name, NodeIndex a, NodeIndex b, double r_ohm)
    : ComponentImpl(std::move(name)), a_{a}, b_{b}, g_s_(1.0 / r_ohm) {
  detail::require_positive(r_ohm, this->name(), "r_ohm");
}

void Resistor::stamp_matrix(MatrixStamper& m) const { stamp_branch_conductance<1>(m, a_, b_, scalar(g_s_)); }

void Resistor::update(SolutionView x) { i_a_ = g_s_ * branch_voltage<1>(x, a_, b_)[0]; }

void Resistor::initialize_from_phasors(const PhasorView& v, double) {
  i_a_ = g_s_ * v.branch_voltage<1>(a_, b_)[0].real();
}

Inductor::Inductor(std::string name, NodeIndex a, NodeIndex b, double l_h)
    : ComponentImpl(std::move(name)), a_{a}, b_{b}, l_h_(l_h) {
  detail::require_positive(l_h, this->name(), "l_h");
}

void Inductor::prepare(const PrepareContext& ctx) { rl_.configure_rl(scalar(0.0), scalar(l_h_), ctx.step_s); }
void Inductor::stamp_matrix(MatrixStamper& m) const { stamp_branch_conductance<1>(m, a_, b_, rl_.conductance_s()); }
void Inductor::stamp_history(RhsView rhs) const { inject_branch_current<1>(rhs, a_, b_, rl_.history_a()); }
void Inductor::set_next_step_rule(IntegrationRule rule) { rl_.set_history_rule(rule); }
void Inductor::update(SolutionView x) { rl_.advance(branch_voltage<1>(x, a_, b_)); }
void Inductor::initialize_from_phasors(const PhasorView& v, double omega_rad_s) {
  rl_.set_steady_state(v.branch_voltage<1>(a_, b_), omega_rad_s);
}
void Inductor::reset_state() { rl_.set_state(scalar_vec(0.0), scalar_vec(0.0)); }

Capacitor::Capacitor(std::string name, NodeIndex a, NodeIndex b, double c_f)
    : ComponentImpl(std::move(name)), a_{a}, b_{b}, c_f_(c_f) {
  detail::require_positive(c_f, this->name(), "c_f");
}

void Capacitor::prepare(const PrepareContext& ctx) { c_.configure(scalar(c_f_), ctx.step_s); }
void Capacitor::stamp_matrix(MatrixStamper& m) const { stamp_branch_conductance<1>(m, a_, b_, c_.conductance_s()); }
void Capacitor::stamp_history(RhsView rhs) const { inject_branch_current<1>(rhs, a_, b_, c_.history_a()); }
void Capacitor::set_next_step_rule(IntegrationRule rule) { c_.set_history_rule(rule); }
void Capacitor::update(SolutionView x) { c_.advance(branch_voltage<1>(x, a_, b_)); }
void Capacitor::initialize_from_phasors(const PhasorView& v, double omega_rad_s) {
  c_.set_steady_state(v.branch_voltage<1>(a_, b_), omega_rad_s);
}
void Capacitor::reset_state() { c_.set_state(scalar_vec(0.0), scalar_vec(0.0)); }

}  // namespace nmg::emt
