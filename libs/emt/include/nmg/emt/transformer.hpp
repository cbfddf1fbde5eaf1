#pragma once
// Multi-winding transformer as coupled inductors, one core leg per phase (a bank of
// single-phase units; the zero-sequence coupling of a three-leg core is not modelled).
//
// Per leg, with the turns a_k = (V_k tap_k) / (V_1 tap_1) of winding k referred to
// winding 1, the inverse inductance matrix is built the EMTP way (Dommel): the pairwise
// short-circuit inductances L_1k and L_jk (from x_pu on the winding-1 base) give the
// (W-1)x(W-1) matrix L_B, (L_B)_ij = (L_1i + L_1j - L_ij) / 2, Gamma' = A^T L_B^-1 A with
// A = [1 | -I], then Gamma_kl = Gamma'_kl / (a_k a_l). A magnetizing inductance adds
// 1/L_m to Gamma'_11 (behind R_1); a core-loss resistance sits across winding 1.
// Without magnetizing branch Gamma is singular, which the Gamma-form companion allows.
// A tap change recomputes the companion and restamps (a numeric refactor only).

#include <array>

#include "nmg/emt/component.hpp"
#include "nmg/emt/rl_companion.hpp"

namespace nmg::emt {

enum class WindingConnection {
  wye,       ///< leg p between phase p and the neutral (kGround: grounded wye)
  delta_ab,  ///< leg p between phase p and phase p+1: a-b, b-c, c-a
  delta_ac,  ///< leg p between phase p and phase p-1: a-c, b-a, c-b
};

struct Winding {
  WindingConnection connection = WindingConnection::wye;
  Nodes<3> nodes{kGround, kGround, kGround};  ///< single-phase: only nodes[0] is used
  NodeIndex neutral = kGround;                ///< wye neutral, or the other terminal of a single-phase winding
  double rated_v = 0.0;  ///< three-phase: line-to-line rms; single-phase: winding rms
  double tap = 1.0;      ///< per-unit turns multiplier
  double r_pu = 0.0;     ///< winding resistance on its own base
};

template <int W>
struct TransformerParameters {
  static constexpr int kPairs = W * (W - 1) / 2;
  int phases = 3;        ///< 1 or 3
  double rated_va = 0.0; ///< total of all phases
  double frequency_hz = 60.0;
  std::array<Winding, W> windings{};
  /// Short-circuit reactances in pu on winding-1 rating: {x12} or {x12, x13, x23}.
  std::array<double, kPairs> x_pu{};
  double x_magnetizing_pu = 0.0;  ///< 0: no magnetizing branch
  double r_core_pu = 0.0;         ///< 0: no core loss
};

template <int W>
class Transformer final : public ComponentImpl<Transformer<W>> {
 public:
  Transformer(std::string name, const TransformerParameters<W>& p);

  void prepare(const PrepareContext& ctx) override;
  void stamp_matrix(MatrixStamper& m) const override;
  void stamp_history(RhsView rhs) const override;
  void set_next_step_rule(IntegrationRule rule) override;
  void update(SolutionView x) override;
  void initialize_from_phasors(const PhasorView& v, double omega_rad_s) override;
  void reset_state() override;

  /// Changes a winding tap; takes effect at the next step through a restamp.
  void set_tap(int winding, double tap);
  /// Current into winding k's first terminal of leg p, core loss included.
  Vec<W> winding_current_a(int leg) const;
  /// The leg's inverse inductance matrix (1/H), for inspection and tests.
  Mat<W> gamma_per_h() const;

 private:
  void configure();
  int legs() const { return p_.phases; }

  TransformerParameters<W> p_;
  std::array<Nodes<W>, 3> from_{}, to_{};
  Mat<W> r_ohm_ = Mat<W>::Zero();
  double g_core_s_ = 0.0;
  double step_s_ = 0.0;
  std::array<RlCompanion<W>, 3> legs_{};
  std::array<Vec<W>, 3> v_v_{};
};

}  // namespace nmg::emt
