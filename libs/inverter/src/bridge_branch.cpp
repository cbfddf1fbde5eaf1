#include "nmg/inverter/bridge_branch.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace nmg::inverter {

using emt::kGround;

BridgeBranch::BridgeBranch(std::string name, emt::Nodes<3> filter_nodes, double r_ohm, double l_h,
                           double expected_step_s)
    : ComponentImpl<BridgeBranch>(std::move(name)), to_(filter_nodes), r_ohm_(r_ohm), l_h_(l_h),
      expected_step_s_(expected_step_s) {
  if (!(std::isfinite(l_h) && l_h > 0.0 && std::isfinite(r_ohm) && r_ohm >= 0.0))
    throw std::invalid_argument(this->name() + ": needs l_h > 0 and r_ohm >= 0");
  for (emt::NodeIndex n : to_)
    if (n == kGround) throw std::invalid_argument(this->name() + ": filter nodes must not be ground");
}

void BridgeBranch::prepare(const emt::PrepareContext& ctx) {
  if (std::abs(ctx.step_s - expected_step_s_) > 1e-12 * expected_step_s_)
    throw std::invalid_argument(name() + ": simulation step differs from the inverter's emt_step_s");
  const double two_l_over_h = 2.0 * l_h_ / ctx.step_s;
  g_s_ = 1.0 / (r_ohm_ + two_l_over_h);
  b_ = g_s_ * (two_l_over_h - r_ohm_);
  refresh_history();
}

void BridgeBranch::stamp_matrix(emt::MatrixStamper& m) const {
  for (emt::NodeIndex n : to_) m.add(n, n, g_s_);
}

void BridgeBranch::stamp_sources(emt::RhsView rhs, double /*t_next_s*/) const {
  const double gain = source_gain_s();
  for (int k = 0; k < 3; ++k) rhs[to_[static_cast<std::size_t>(k)]] += gain * e_avg_v_[k];
}

void BridgeBranch::stamp_history(emt::RhsView rhs) const {
  for (int k = 0; k < 3; ++k) rhs[to_[static_cast<std::size_t>(k)]] += ih_a_[k];
}

void BridgeBranch::set_next_step_rule(emt::IntegrationRule rule) {
  rule_ = rule;
  // Backward Euler at h/2: G 2L/h i(n) = (1 + B)/2 i(n).
  ih_a_ = rule == emt::IntegrationRule::trapezoidal ? emt::Vec<3>(-g_s_ * v_v_ + b_ * i_a_)
                                                     : emt::Vec<3>(0.5 * (1.0 + b_) * i_a_);
}

void BridgeBranch::update(emt::SolutionView x) {
  v_v_ = emt::node_voltages<3>(x, to_);
  i_a_ = -g_s_ * v_v_ + ih_a_ + source_gain_s() * e_avg_v_;
  refresh_history();
}

void BridgeBranch::initialize_from_phasors(const emt::PhasorView& v, double omega_rad_s) {
  const emt::CVec<3> v_node = v.branch_voltage<3>(to_, emt::ground_nodes<3>());
  const std::complex<double> z(r_ohm_, omega_rad_s * l_h_);
  const emt::CVec<3> i = (e_init_v_ - v_node) / z;
  v_v_ = v_node.real();
  i_a_ = i.real();
  e_avg_v_ = e_init_v_.real();
  refresh_history();
}

void BridgeBranch::reset_state() {
  v_v_.setZero();
  i_a_.setZero();
  e_avg_v_.setZero();
  refresh_history();
}

}  // namespace nmg::inverter
