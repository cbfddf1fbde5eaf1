#include "nmg/sparse/fixed_pattern_lu.hpp"

namespace nmg::sparse {

namespace {

// resize() without shrinking: a reload with the same sizes keeps every buffer (no allocation).
template <class T>
void fit(std::vector<T>& v, std::size_t n) {
  if (v.size() != n) v.resize(n);
}

}  // namespace

void FixedPatternLu::add_column(int pivot, bool divide, double diag, const int* rows, const double* values,
                                int begin, int end, int skip_row) {
  const std::size_t before = rows_.size();
  for (int p = begin; p < end; ++p) {
    if (rows[p] == skip_row) continue;  // the diagonal of L (1) or U (the pivot, divided by instead)
    rows_.push_back(rows[p]);
    values_.push_back(values[p]);
  }
  if (!divide && rows_.size() == before) return;  // nothing to do for this column
  columns_.push_back({pivot, static_cast<int>(rows_.size()), divide, diag});
}

bool FixedPatternLu::load(klu_symbolic* symbolic, klu_numeric* numeric, klu_common* common) {
  const int n = symbolic->n;
  const int nblocks = symbolic->nblocks;
  fit(lp_, static_cast<std::size_t>(n) + 1);
  fit(up_, static_cast<std::size_t>(n) + 1);
  fit(fp_, static_cast<std::size_t>(n) + 1);
  fit(li_, static_cast<std::size_t>(numeric->lnz));
  fit(lx_, static_cast<std::size_t>(numeric->lnz));
  fit(ui_, static_cast<std::size_t>(numeric->unz));
  fit(ux_, static_cast<std::size_t>(numeric->unz));
  // +1: klu_extract writes nothing for an empty F, but data() of an empty vector may be null.
  fit(fi_, static_cast<std::size_t>(numeric->nzoff) + 1);
  fit(fx_, static_cast<std::size_t>(numeric->nzoff) + 1);
  fit(row_perm_, static_cast<std::size_t>(n));
  fit(col_perm_, static_cast<std::size_t>(n));
  fit(row_scale_, static_cast<std::size_t>(n));
  fit(block_, static_cast<std::size_t>(nblocks) + 1);
  fit(y_, static_cast<std::size_t>(n));
  if (klu_extract(numeric, symbolic, lp_.data(), li_.data(), lx_.data(), up_.data(), ui_.data(), ux_.data(),
                  fp_.data(), fi_.data(), fx_.data(), row_perm_.data(), col_perm_.data(), row_scale_.data(),
                  block_.data(), common) != 1) {
    n_ = 0;
    return false;
  }
  // clear() keeps the capacity: with the same pattern the push_backs below do not allocate.
  rows_.clear();
  values_.clear();
  columns_.clear();
  rows_.reserve(static_cast<std::size_t>(numeric->lnz + numeric->unz + numeric->nzoff));
  values_.reserve(rows_.capacity());
  columns_.reserve(3 * static_cast<std::size_t>(n));
  for (int b = nblocks - 1; b >= 0; --b) {
    const int k1 = block_[static_cast<std::size_t>(b)];
    const int k2 = block_[static_cast<std::size_t>(b) + 1];
    // klu_solve divides a 1x1 block by its pivot only (no L or U columns to visit).
    if (k2 - k1 > 1) {
      for (int k = k1; k < k2; ++k)
        add_column(k, false, 1.0, li_.data(), lx_.data(), lp_[static_cast<std::size_t>(k)],
                   lp_[static_cast<std::size_t>(k) + 1], k);
    }
    for (int k = k2 - 1; k >= k1; --k) {
      const int begin = up_[static_cast<std::size_t>(k)];
      const int end = up_[static_cast<std::size_t>(k) + 1];
      double diag = 0.0;
      for (int p = begin; p < end; ++p)
        if (ui_[static_cast<std::size_t>(p)] == k) diag = ux_[static_cast<std::size_t>(p)];
      add_column(k, true, diag, ui_.data(), ux_.data(), begin, end, k);
    }
    if (b > 0) {
      for (int k = k1; k < k2; ++k)
        add_column(k, false, 1.0, fi_.data(), fx_.data(), fp_[static_cast<std::size_t>(k)],
                   fp_[static_cast<std::size_t>(k) + 1], -1);
    }
  }
  n_ = n;
  return true;
}

}  // namespace nmg::sparse
