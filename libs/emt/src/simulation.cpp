#include "nmg/emt/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "nmg/emt/breaker.hpp"
#include "nmg/emt/errors.hpp"

namespace nmg::emt {

Simulation::Simulation(Circuit circuit, SimulationOptions options)
    : circuit_(std::move(circuit)), options_(options) {
  if (!(options_.step_s > 0.0) || !std::isfinite(options_.step_s)) {
    throw std::invalid_argument("Simulation: step_s must be finite and > 0");
  }
  if (!(options_.fresh_factorization_rcond_ratio >= 0.0 && options_.fresh_factorization_rcond_ratio <= 1.0)) {
    throw std::invalid_argument("Simulation: fresh_factorization_rcond_ratio must be in [0, 1]");
  }
  const std::size_t count = circuit_.components().size();
  restamps_.reserve(count);
  unknowns_ = circuit_.node_count();
  for (std::size_t k = 0; k < count; ++k) {
    Component& c = *circuit_.components()[k];
    components_.push_back(&c);
    extra_begin_.push_back(unknowns_);
    unknowns_ += c.extra_unknown_count();
    c.attach(&restamps_, k);
    if (c.has_sources()) sources_.push_back(&c);
    c.prepare({options_.step_s, extra_begin_.back()});
  }
  if (unknowns_ == 0) throw std::invalid_argument("Simulation: the circuit has no unknowns");

  std::vector<MatrixPosition> positions;
  std::vector<double> values;
  MatrixStamper recorder = MatrixStamper::recording(positions, values);
  for (Component* c : components_) {
    stamp_begin_.push_back(positions.size());
    c->stamp_matrix(recorder);
    for (std::size_t p = stamp_begin_.back(); p < positions.size(); ++p) {
      if (positions[p].row >= unknowns_ || positions[p].col >= unknowns_) {
        throw std::out_of_range("component '" + c->name() + "' stamps unknown " +
                                std::to_string(std::max(positions[p].row, positions[p].col)) + " of " +
                                std::to_string(unknowns_));
      }
    }
  }
  stamp_begin_.push_back(positions.size());

  std::vector<bool> touched(static_cast<std::size_t>(unknowns_), false);
  for (const MatrixPosition& p : positions) touched[static_cast<std::size_t>(p.col)] = true;
  for (UnknownIndex u = 0; u < unknowns_; ++u) {
    if (!touched[static_cast<std::size_t>(u)]) {
      throw SingularMatrixError("the matrix is singular: " + unknown_name(u) + " is connected to nothing");
    }
  }

  system_ = SparseSystem(unknowns_, std::move(positions), std::move(values));
  solver_ = std::make_unique<KluSolver>(system_, options_.min_rcond);
  factor_checked(true);
  stats_.refactorizations = 0;
  stats_.condition_1norm = solver_->condition_estimate();
  stats_.unknowns = unknowns_;
  stats_.nonzeros = system_.nonzeros();
  buffer_.assign(static_cast<std::size_t>(unknowns_) + 1, 0.0);
  history_.assign(buffer_.size(), 0.0);
  rebuild_history(IntegrationRule::trapezoidal);
}

void Simulation::rebuild_history(IntegrationRule rule) {
  std::fill(history_.begin(), history_.end(), 0.0);
  const RhsView h(history_.data());
  for (Component* c : components_) {
    c->set_next_step_rule(rule);
    c->stamp_history(h);
  }
}

Simulation::~Simulation() {
  for (Component* c : components_) c->attach(nullptr, 0);
}

void Simulation::factor_checked(bool first) {
  try {
    if (first) {
      solver_->factor();
      pivoting_rcond_ = solver_->rcond();
    } else {
      const double fresh_below = std::max(options_.min_rcond, options_.fresh_factorization_rcond_ratio * pivoting_rcond_);
      if (solver_->refactor(fresh_below)) {
        ++stats_.fresh_factorizations;
        pivoting_rcond_ = solver_->rcond();
      }
    }
  } catch (const SingularMatrixError& e) {
    const int col = solver_->singular_column();
    if (col < 0 || col >= unknowns_) throw;
    throw SingularMatrixError(std::string(e.what()) + " at " + unknown_name(col) +
                              " (a floating node or a loop of ideal sources?)");
  }
  stats_.rcond = solver_->rcond();
  stats_.factor_nonzeros = solver_->factor_nonzeros();
}

void Simulation::initialize_zero_state() {
  for (Component* c : components_) c->reset_state();
  std::fill(buffer_.begin(), buffer_.end(), 0.0);
  rebuild_history(IntegrationRule::trapezoidal);
  step_index_ = 0;
}

void Simulation::initialize_from_phasors(std::span<const std::complex<double>> node_voltage_v, double frequency_hz) {
  if (node_voltage_v.size() != static_cast<std::size_t>(circuit_.node_count())) {
    throw std::invalid_argument("initialize_from_phasors: got " + std::to_string(node_voltage_v.size()) +
                                " phasors for " + std::to_string(circuit_.node_count()) + " nodes");
  }
  const double omega = 2.0 * std::numbers::pi * frequency_hz;
  const PhasorView view(node_voltage_v);
  for (Component* c : components_) c->initialize_from_phasors(view, omega);
  std::fill(buffer_.begin(), buffer_.end(), 0.0);
  for (std::size_t n = 0; n < node_voltage_v.size(); ++n) buffer_[n + 1] = node_voltage_v[n].real();
  rebuild_history(IntegrationRule::trapezoidal);
  step_index_ = 0;
}

void Simulation::set_switch(Switch& sw, bool closed) { sw.set_closed(closed); }

void Simulation::apply_restamps() {
  restamps_.drain([this](Component& c) {
    const std::size_t begin = stamp_begin_[c.simulation_index()];
    const std::size_t end = stamp_begin_[c.simulation_index() + 1];
    MatrixStamper stamper = MatrixStamper::overwriting(system_.positions(begin, end), system_.contributions(begin, end));
    c.stamp_matrix(stamper);
    if (stamper.count() != end - begin) throw std::logic_error("component '" + c.name() + "' changed its stamp count");
    system_.refresh(begin, end);
  });
  factor_checked(false);
  ++stats_.refactorizations;
}

void Simulation::step() {
  if (!restamps_.empty()) {
    const bool damped = restamps_.holds_topology_change() &&
                        options_.switching_damping == SwitchingDamping::critical_damping_adjustment;
    apply_restamps();
    if (damped) {
      step_critically_damped();
      return;
    }
    // A tap change reconfigures companions and so their history terms.
    rebuild_history(IntegrationRule::trapezoidal);
  }
  solve_and_advance(static_cast<double>(step_index_ + 1) * options_.step_s);
  ++step_index_;
}

void Simulation::step_critically_damped() {
  // Two backward-Euler half steps across the event on the same matrix, histories from
  // the components' states; the second half step's advance() leaves the trapezoidal
  // history for the next step. Sources at t_n + h/2, then at t_{n+1}.
  const double t_half_s = (static_cast<double>(step_index_) + 0.5) * options_.step_s;
  rebuild_history(IntegrationRule::backward_euler_half_step);
  solve_and_advance(t_half_s);
  rebuild_history(IntegrationRule::backward_euler_half_step);
  solve_and_advance(static_cast<double>(step_index_ + 1) * options_.step_s);
  ++stats_.critically_damped_steps;
  ++step_index_;
}

void Simulation::solve_and_advance(double t_end_s) {
  std::copy(history_.begin(), history_.end(), buffer_.begin());
  const RhsView rhs(buffer_.data());
  for (const Component* c : sources_) c->stamp_sources(rhs, t_end_s);
  buffer_[0] = 0.0;  // the ground slot reads 0 (components skip injections at kGround)
  solver_->solve_in_place({buffer_.data() + 1, buffer_.size() - 1});
  check_finite(t_end_s);
  const SolutionView x(buffer_.data());
  std::fill(history_.begin(), history_.end(), 0.0);
  const RhsView next_history(history_.data());
  for (Component* c : components_) c->advance(x, next_history);
}

void Simulation::check_finite(double t_end_s) const {
  // One sum: a NaN or infinity anywhere makes it non-finite; the search runs only then. Four
  // partial sums, because one chain of dependent additions costs an addition's latency per
  // unknown (perf: 2.9 % of the plant's step, 1.0 % with four).
  std::array<double, 4> partial{};
  const std::size_t n = buffer_.size();
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    for (std::size_t j = 0; j < 4; ++j) partial[j] += buffer_[i + j];
  }
  for (; i < n; ++i) partial[0] += buffer_[i];
  if (std::isfinite((partial[0] + partial[1]) + (partial[2] + partial[3]))) return;
  for (std::size_t k = 1; k < buffer_.size(); ++k) {
    if (!std::isfinite(buffer_[k])) {
      const auto u = static_cast<UnknownIndex>(k - 1);
      throw NonFiniteSolutionError("non-finite solution " + std::to_string(buffer_[k]) + " at " + unknown_name(u) +
                                   ", step " + std::to_string(step_index_ + 1) + " (t = " +
                                   std::to_string(t_end_s) + " s); a source or a parameter is NaN or infinite?");
    }
  }
  throw NonFiniteSolutionError("non-finite solution: finite values overflow when summed");
}

std::string Simulation::unknown_name(UnknownIndex u) const {
  if (u >= 0 && u < circuit_.node_count()) return "node '" + circuit_.node_name(u) + "' (unknown " + std::to_string(u) + ")";
  for (std::size_t k = 0; k < components_.size(); ++k) {
    const int first = extra_begin_[k];
    const int count = components_[k]->extra_unknown_count();
    if (u >= first && u < first + count) {
      return "current " + std::to_string(u - first) + " of '" + components_[k]->name() + "' (unknown " +
             std::to_string(u) + ")";
    }
  }
  return "unknown " + std::to_string(u);
}

}  // namespace nmg::emt
