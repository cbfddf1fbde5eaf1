#pragma once
// Index and fixed-size matrix types shared by every EMT component.

#include <array>
#include <complex>

#include <Eigen/Core>

namespace nmg::emt {

/// Index of an MNA unknown: node voltages come first, then the extra unknowns
/// (branch currents of voltage-imposing sources).
using UnknownIndex = int;
/// A node is an unknown whose value is a voltage to ground. Every phase of a bus
/// is its own node.
using NodeIndex = UnknownIndex;
/// The reference node. Stamps on it are dropped; its voltage reads as 0.
inline constexpr NodeIndex kGround = -1;

template <int N>
using Nodes = std::array<NodeIndex, N>;
template <int N>
using Mat = Eigen::Matrix<double, N, N>;
template <int N>
using Vec = Eigen::Matrix<double, N, 1>;
template <int N>
using CMat = Eigen::Matrix<std::complex<double>, N, N>;
template <int N>
using CVec = Eigen::Matrix<std::complex<double>, N, 1>;

}  // namespace nmg::emt

namespace nmg::emt {

/// y = a x for the small fixed sizes of the hot loop, always inlined (Eigen's product
/// stays an out-of-line call at -O2, a measurable cost at 3x3).
template <int N>
[[gnu::always_inline]] inline Vec<N> matvec(const Mat<N>& a, const Vec<N>& x) {
  Vec<N> y;
#pragma GCC unroll 4
  for (int i = 0; i < N; ++i) {
    double s = 0.0;
#pragma GCC unroll 4
    for (int j = 0; j < N; ++j) s += a(i, j) * x[j];
    y[i] = s;
  }
  return y;
}

}  // namespace nmg::emt
