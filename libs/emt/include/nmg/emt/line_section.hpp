#pragma once
// Line section: N coupled phases, series R-L matrices and an optional shunt capacitance
// matrix split half at each end (nominal pi), like an OpenDSS Line with a LineCode.

#include "nmg/emt/c_companion.hpp"
#include "nmg/emt/component.hpp"
#include "nmg/emt/rl_companion.hpp"

namespace nmg::emt {

template <int N>
struct LineParameters {
  Mat<N> r_ohm = Mat<N>::Zero();  ///< series resistance of the whole section
  Mat<N> l_h = Mat<N>::Zero();    ///< series inductance of the whole section
  Mat<N> c_f = Mat<N>::Zero();    ///< total nodal shunt capacitance (zero: no shunt)

  /// From per-length matrices (any length unit, the same for all three and length).
  static LineParameters per_length(const Mat<N>& r_ohm_per_len, const Mat<N>& x_ohm_per_len,
                                   const Mat<N>& c_f_per_len, double length, double frequency_hz);
};

template <int N>
class LineSection final : public ComponentImpl<LineSection<N>> {
 public:
  LineSection(std::string name, Nodes<N> from, Nodes<N> to, const LineParameters<N>& p);

  void prepare(const PrepareContext& ctx) override;
  void stamp_matrix(MatrixStamper& m) const override;
  void stamp_history(RhsView rhs) const override;
  void set_next_step_rule(IntegrationRule rule) override;
  void update(SolutionView x) override;
  void initialize_from_phasors(const PhasorView& v, double omega_rad_s) override;
  void reset_state() override;

  /// Current in the series branch, from -> to.
  const Vec<N>& series_current_a() const { return series_.current_a(); }
  /// Current entering the section at the from (to) terminals, shunt included.
  Vec<N> from_current_a() const;
  Vec<N> to_current_a() const;

 private:
  static constexpr Nodes<N> ground_ = ground_nodes<N>();
  // Hot data (used every step) first, parameters last.
  Nodes<N> from_, to_;
  bool has_shunt_;
  RlCompanion<N> series_;
  CCompanion<N> shunt_from_, shunt_to_;
  LineParameters<N> p_;
};

}  // namespace nmg::emt
