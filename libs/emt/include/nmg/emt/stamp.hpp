#pragma once
// Stamping helpers: the only place that knows how a branch maps onto MNA rows.
//
// Every multi-phase element (line section, transformer leg, load, breaker) is a set
// of N branches k = from[k] -> to[k] with an N x N companion conductance G and a
// history current ih: i = G (v_from - v_to) + ih. One block helper stamps that for
// any N; DPsim writes the same 3x3 stamp out element by element in every component.

#include <cstddef>
#include <span>
#include <vector>

#include "nmg/emt/types.hpp"

namespace nmg::emt {

/// Position of one matrix contribution (row, col), both non-ground unknowns.
struct MatrixPosition {
  UnknownIndex row;
  UnknownIndex col;
  bool operator==(const MatrixPosition&) const = default;
};

/// Receives matrix contributions from a component. In recording mode (finalize) it
/// appends positions and values; in overwrite mode (restamp after a breaker event or a
/// tap change) it rewrites the values of the same positions in the same order, without
/// allocating, and throws std::logic_error if a component stamps a different pattern.
class MatrixStamper {
 public:
  static MatrixStamper recording(std::vector<MatrixPosition>& positions, std::vector<double>& values);
  static MatrixStamper overwriting(std::span<const MatrixPosition> positions, std::span<double> values);

  /// Adds value at (row, col); contributions on the ground row or column are dropped.
  void add(UnknownIndex row, UnknownIndex col, double value);
  /// Number of contributions taken so far.
  std::size_t count() const { return count_; }

 private:
  MatrixStamper() = default;
  std::vector<MatrixPosition>* record_positions_ = nullptr;
  std::vector<double>* record_values_ = nullptr;
  std::span<const MatrixPosition> expected_positions_;
  std::span<double> overwrite_values_;
  std::size_t count_ = 0;
};

/// Stamps the conductance block g (siemens) of N coupled branches from[k] -> to[k].
template <int N>
void stamp_branch_conductance(MatrixStamper& m, const Nodes<N>& from, const Nodes<N>& to, const Mat<N>& g) {
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) {
      const double gij = g(i, j);
      m.add(from[i], from[j], gij);
      m.add(from[i], to[j], -gij);
      m.add(to[i], from[j], -gij);
      m.add(to[i], to[j], gij);
    }
  }
}

/// Right-hand side of one step. Slot 0 of the storage is a sink for the ground node,
/// so injections at kGround need no branch in the hot loop.
class RhsView {
 public:
  explicit RhsView(double* storage_with_ground_slot) : slots_(storage_with_ground_slot) {}
  double& operator[](UnknownIndex u) const { return slots_[u + 1]; }

 private:
  double* slots_;
};

/// Solution of one step, with the ground slot reading 0.
class SolutionView {
 public:
  explicit SolutionView(const double* storage_with_ground_slot) : slots_(storage_with_ground_slot) {}
  double operator[](UnknownIndex u) const { return slots_[u + 1]; }

 private:
  const double* slots_;
};

/// Injects the history currents of N branches: a current ih flowing from -> to inside
/// the branch leaves node from and enters node to.
/// Ground terminals are skipped rather than sunk into the ground slot: hundreds of
/// read-modify-writes of one address form a store-forwarding chain that costs more
/// than the well-predicted branch.
template <int N>
[[gnu::always_inline]] inline void inject_branch_current(RhsView rhs, const Nodes<N>& from, const Nodes<N>& to, const Vec<N>& ih_a) {
#pragma GCC unroll 4
  for (int k = 0; k < N; ++k) {
    if (from[k] != kGround) rhs[from[k]] -= ih_a[k];
    if (to[k] != kGround) rhs[to[k]] += ih_a[k];
  }
}

/// Voltages v_from - v_to of N branches.
template <int N>
[[gnu::always_inline]] inline Vec<N> branch_voltage(SolutionView x, const Nodes<N>& from, const Nodes<N>& to) {
  Vec<N> v;
#pragma GCC unroll 4
  for (int k = 0; k < N; ++k) v[k] = x[from[k]] - x[to[k]];
  return v;
}

/// Node voltages to ground of N nodes.
template <int N>
[[gnu::always_inline]] inline Vec<N> node_voltages(SolutionView x, const Nodes<N>& nodes) {
  Vec<N> v;
#pragma GCC unroll 4
  for (int k = 0; k < N; ++k) v[k] = x[nodes[k]];
  return v;
}

/// The same N terminals all tied to ground (shunt elements).
template <int N>
constexpr Nodes<N> ground_nodes() {
  Nodes<N> g{};
  g.fill(kGround);
  return g;
}

}  // namespace nmg::emt
