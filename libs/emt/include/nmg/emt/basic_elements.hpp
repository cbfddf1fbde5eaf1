#pragma once
// Single-phase two-terminal elements between nodes a and b (either may be kGround).

#include "nmg/emt/c_companion.hpp"
#include "nmg/emt/component.hpp"
#include "nmg/emt/rl_companion.hpp"

namespace nmg::emt {

class Resistor final : public ComponentImpl<Resistor> {
 public:
  Resistor(std::string name, NodeIndex a, NodeIndex b, double r_ohm);

  void prepare(const PrepareContext&) override {}
  void stamp_matrix(MatrixStamper& m) const override;
  void stamp_history(RhsView) const override {}
  void set_next_step_rule(IntegrationRule) override {}
  void update(SolutionView x) override;
  void initialize_from_phasors(const PhasorView& v, double omega_rad_s) override;
  void reset_state() override { i_a_ = 0.0; }

  /// Current from a to b after the last step.
  double current_a() const { return i_a_; }

 private:
  Nodes<1> a_, b_;
  double g_s_;
  double i_a_ = 0.0;
};

/// Pure inductor (trapezoidal companion G = h / 2L).
class Inductor final : public ComponentImpl<Inductor> {
 public:
  Inductor(std::string name, NodeIndex a, NodeIndex b, double l_h);

  void prepare(const PrepareContext& ctx) override;
  void stamp_matrix(MatrixStamper& m) const override;
  void stamp_history(RhsView rhs) const override;
  void set_next_step_rule(IntegrationRule rule) override;
  void update(SolutionView x) override;
  void initialize_from_phasors(const PhasorView& v, double omega_rad_s) override;
  void reset_state() override;

  double current_a() const { return rl_.current_a()[0]; }

 private:
  Nodes<1> a_, b_;
  double l_h_;
  RlCompanion<1> rl_;
};

class Capacitor final : public ComponentImpl<Capacitor> {
 public:
  Capacitor(std::string name, NodeIndex a, NodeIndex b, double c_f);

  void prepare(const PrepareContext& ctx) override;
  void stamp_matrix(MatrixStamper& m) const override;
  void stamp_history(RhsView rhs) const override;
  void set_next_step_rule(IntegrationRule rule) override;
  void update(SolutionView x) override;
  void initialize_from_phasors(const PhasorView& v, double omega_rad_s) override;
  void reset_state() override;

  double current_a() const { return c_.current_a()[0]; }
  double voltage_v() const { return c_.voltage_v()[0]; }

 private:
  Nodes<1> a_, b_;
  double c_f_;
  CCompanion<1> c_;
};

}  // namespace nmg::emt
