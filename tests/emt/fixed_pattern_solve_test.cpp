// The solve specialised to the factors' fixed pattern (nmg/sparse/fixed_pattern_lu.hpp, used by
// every EMT step) against klu_solve itself and against the matrix: the same arithmetic in the
// same order, so the solution must be bit-identical to klu_solve's, and A x must give b back.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "nmg/emt/klu_solver.hpp"
#include "nmg/emt/sparse_system.hpp"

namespace nmg::emt {
namespace {

// A block upper triangular matrix with blocks of sizes 1 to 6, random couplings inside each
// block and from later blocks' columns into earlier rows (KLU's off-diagonal part F), and
// diagonally weighted so that partial pivoting still picks some off-diagonal pivots. Row
// scales spread over six decades, as conductances do (1 MOhm to 1 mOhm).
SparseSystem block_triangular_system(int blocks, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<MatrixPosition> positions;
  std::vector<double> values;
  std::vector<int> start;
  int n = 0;
  for (int b = 0; b < blocks; ++b) {
    start.push_back(n);
    n += 1 + b % 6;
  }
  start.push_back(n);
  std::vector<double> row_scale(static_cast<std::size_t>(n));
  for (double& s : row_scale) s = std::pow(10.0, 6.0 * (value(rng) + 1.0) / 2.0 - 3.0);
  for (int b = 0; b < blocks; ++b) {
    for (int r = start[static_cast<std::size_t>(b)]; r < start[static_cast<std::size_t>(b) + 1]; ++r) {
      const double s = row_scale[static_cast<std::size_t>(r)];
      for (int c = start[static_cast<std::size_t>(b)]; c < start[static_cast<std::size_t>(b) + 1]; ++c) {
        positions.push_back({r, c});
        values.push_back(s * (value(rng) + (r == c ? 0.5 : 0.0)));
      }
      // Couplings to a later block's columns: with them the blocks stay triangular (no cycle).
      if (b + 1 < blocks && (r % 3) != 0) {
        positions.push_back({r, start[static_cast<std::size_t>(b) + 1]});
        values.push_back(s * value(rng));
      }
    }
  }
  return SparseSystem(n, std::move(positions), std::move(values));
}

std::vector<double> random_rhs(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-1e3, 1e3);
  std::vector<double> b(static_cast<std::size_t>(n));
  for (double& v : b) v = value(rng);
  return b;
}

// The componentwise backward error max_i |A x - b|_i / (|A| |x| + |b|)_i (Oettli-Prager): the
// second method, independent of any factorization and of how the rows are scaled.
double backward_error(const SparseSystem& a, const std::vector<double>& x, const std::vector<double>& b) {
  std::vector<double> r(b.size(), 0.0), scale(b.size(), 0.0);
  for (int c = 0; c < a.size(); ++c)
    for (int p = a.col_ptr()[static_cast<std::size_t>(c)]; p < a.col_ptr()[static_cast<std::size_t>(c) + 1]; ++p) {
      const auto i = static_cast<std::size_t>(a.row_idx()[static_cast<std::size_t>(p)]);
      const double term = a.values()[static_cast<std::size_t>(p)] * x[static_cast<std::size_t>(c)];
      r[i] += term;
      scale[i] += std::abs(term);
    }
  double worst = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) worst = std::max(worst, std::abs(r[i] - b[i]) / (scale[i] + std::abs(b[i])));
  return worst;
}

void expect_same_as_klu_solve(KluSolver& solver, const SparseSystem& a, unsigned seed) {
  const std::vector<double> b = random_rhs(a.size(), seed);
  std::vector<double> fixed = b, reference = b;
  solver.solve_in_place(fixed);
  solver.klu_solve_in_place(reference);
  for (std::size_t k = 0; k < b.size(); ++k) ASSERT_EQ(fixed[k], reference[k]) << "unknown " << k;
  // LU with partial pivoting is backward stable: a few eps (2.2e-16) times the pivot growth.
  // A wrong permutation, scaling or pivot gives O(1).
  EXPECT_LT(backward_error(a, fixed, b), 1e-11);
}

TEST(FixedPatternSolve, IsBitIdenticalToKluSolveOnABlockTriangularMatrix) {
  SparseSystem a = block_triangular_system(60, 1);
  KluSolver solver(a, 0.0);
  solver.factor();
  for (unsigned seed = 10; seed < 15; ++seed) expect_same_as_klu_solve(solver, a, seed);
}

TEST(FixedPatternSolve, FollowsARefactorizationAndAFreshFactorization) {
  SparseSystem a = block_triangular_system(40, 2);
  KluSolver solver(a, 0.0);
  solver.factor();
  // New values on the same pattern (what a breaker event does): klu_refactor, same pivot order.
  double* values = a.values_data();
  for (std::size_t k = 0; k < a.nonzeros(); ++k) values[k] *= 1.0 + 0.25 * std::sin(static_cast<double>(k));
  EXPECT_FALSE(solver.refactor(0.0));
  expect_same_as_klu_solve(solver, a, 20);
  // A refactor whose rcond is below the ratio is factored afresh (new pivots, new pattern of L, U).
  for (std::size_t k = 0; k < a.nonzeros(); k += 7) values[k] *= 1e-4;
  EXPECT_TRUE(solver.refactor(1.0));
  expect_same_as_klu_solve(solver, a, 21);
}

}  // namespace
}  // namespace nmg::emt
