#pragma once
// KLU's factors of one real matrix copied out (klu_extract) into contiguous arrays laid out in
// the order the solve visits them, and a solve that is one tight loop over them.
//
// Why: klu_solve is generic (up to 4 right-hand sides per pass, a dispatch per block, the
// factors packed with their indices in per-block arrays and read through per-column pointers).
// An EMT step solves the same matrix, with one right-hand side, hundreds of thousands of times
// between two refactorizations; this solve does exactly klu_solve's arithmetic (same scaling
// divisions, same pivot divisions, same subtractions in the same order), so its solution is
// bit-identical, without the generic parts. Reloaded after every (re)factorization; a
// reload after klu_refactor (same pattern) does not allocate.
//
// Solve order, for A x = b with (R^-1 A)(P, Q) = L U + F (KLU's block triangular form):
//   y[k] = b[P[k]] / Rs[k] (the gather, then the divisions two at a time);
//   for each diagonal block, last to first: L forward (columns ascending), U backward
//   (columns descending, divide by the pivot), then the block's columns of F (ascending);
//   x[Q[k]] = y[k].
// Each of those column visits is one Column below: read y[pivot], optionally divide it by the
// pivot and store it, then y[row] -= value * y[pivot] over the column's entries.

#include <klu.h>

#include <cstddef>
#include <cstring>
#include <vector>

namespace nmg::sparse {

class FixedPatternLu {
 public:
  /// Copies the factors of (symbolic, numeric). False if klu_extract fails (status in common).
  /// Allocates only when the factors grew (the first load, a fresh factorization).
  bool load(klu_symbolic* symbolic, klu_numeric* numeric, klu_common* common);
  bool loaded() const { return n_ > 0; }

  /// Solves A x = b in place on b (n values). No allocation.
  void solve_in_place(double* b) {
    // __restrict: the stores into y cannot change the factors, so they stay in registers.
    double* __restrict y = y_.data();
    const int* __restrict p = row_perm_.data();
    const double* __restrict rs = row_scale_.data();
    for (int k = 0; k < n_; ++k) y[k] = b[p[k]];
    scale_rows(y, rs);
    const int* __restrict rows = rows_.data();
    const double* __restrict values = values_.data();
    int e = 0;
    for (const Column& c : columns_) {
      double yk = y[c.pivot];
      if (c.divide) {
        yk /= c.diag;
        y[c.pivot] = yk;
      }
      for (; e < c.end; ++e) y[rows[e]] -= values[e] * yk;
    }
    const int* __restrict q = col_perm_.data();
    for (int k = 0; k < n_; ++k) b[q[k]] = y[k];
  }

  /// Sizes, for the docs and the benchmarks.
  int size() const { return n_; }
  std::size_t entries() const { return values_.size(); }
  std::size_t column_visits() const { return columns_.size(); }

 private:
  struct Column {
    int pivot;    // the unknown (in pivot order) whose value the column's entries multiply
    int end;      // one past its last entry in rows_ / values_ (it starts where the previous ends)
    bool divide;  // a U column: divide y[pivot] by diag first
    double diag;
  };
  void add_column(int pivot, bool divide, double diag, const int* rows, const double* values, int begin, int end,
                  int skip_row);
  // y[k] /= rs[k], two quotients per instruction (GCC's vector extension; SSE2 divpd on x86-64):
  // the scaling's n independent divisions are throughput-bound, and each quotient is the same
  // correctly rounded division as one at a time.
  void scale_rows(double* __restrict y, const double* __restrict rs) const {
    using Double2 = double __attribute__((vector_size(2 * sizeof(double))));
    int k = 0;
    for (; k + 2 <= n_; k += 2) {
      Double2 num, den;
      std::memcpy(&num, y + k, sizeof num);
      std::memcpy(&den, rs + k, sizeof den);
      num /= den;
      std::memcpy(y + k, &num, sizeof num);
    }
    if (k < n_) y[k] /= rs[k];
  }

  int n_ = 0;
  std::vector<int> row_perm_, col_perm_;  // KLU's P (Pnum) and Q
  std::vector<double> row_scale_;         // KLU's Rs, in pivot order
  std::vector<Column> columns_;           // in solve order
  std::vector<int> rows_;
  std::vector<double> values_;
  std::vector<double> y_;  // workspace
  // klu_extract's outputs (CSC of L with its unit diagonal, U with its diagonal, F), kept for reloads.
  std::vector<int> lp_, li_, up_, ui_, fp_, fi_, block_;
  std::vector<double> lx_, ux_, fx_;
};

}  // namespace nmg::sparse
