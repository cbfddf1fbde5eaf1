#include "nmg/powerflow/load_models.hpp"

#include <cmath>

namespace nmg::powerflow {
namespace {

using Complex = std::complex<double>;
using network::LoadModel;

// What OpenDSS's SetNominalLoad derives from the nominal power, for one piece.
struct Admittances {
  Complex yeq;      // conj(S) / Vbase^2: the load as an impedance at its rated voltage
  Complex yeq95;    // the impedance drawing S at vminpu (0 when vminpu = 0)
  Complex yeq105;   // the impedance drawing S at vmaxpu
  Complex yeq105i;  // the impedance drawing the rated current at vmaxpu (constant I)
  double v_low, v_95, v_105;
};

Admittances admittances(const network::Load& l, Complex s, double v_base) {
  Admittances a;
  a.yeq = std::conj(s) / (v_base * v_base);
  a.yeq95 = l.vmin_pu != 0.0 ? a.yeq / (l.vmin_pu * l.vmin_pu) : Complex{};
  a.yeq105 = l.vmax_pu != 0.0 ? a.yeq / (l.vmax_pu * l.vmax_pu) : a.yeq;
  a.yeq105i = l.vmax_pu != 0.0 ? a.yeq / l.vmax_pu : a.yeq;
  a.v_low = l.vlow_pu * v_base;
  a.v_95 = l.vmin_pu * v_base;
  a.v_105 = l.vmax_pu * v_base;
  return a;
}

// Between vlowpu and vminpu OpenDSS draws a current whose magnitude runs linearly from the
// nominal admittance's current at vlowpu to `i_95` at vminpu (convergence at low voltage).
Complex y_interpolated(const Admittances& a, Complex i_95, double vmag) {
  const Complex i_low = a.yeq * a.v_low;
  const Complex slope = (i_95 - i_low) / (a.v_95 - a.v_low);
  return (i_low + slope * (vmag - a.v_low)) / vmag;
}
Complex y_interpolated_power(const Admittances& a, double vmag) { return y_interpolated(a, a.yeq95 * a.v_95, vmag); }
Complex y_interpolated_current(const Admittances& a, double vmag, double v_base) {
  return y_interpolated(a, a.yeq * v_base, vmag);
}

Complex zipv_current(const network::Load& l, const Admittances& a, Complex s, double v_base, Complex v, double vmag) {
  const auto& z = l.zipv;  // Zp Ip Pp Zq Iq Pq cut-off
  auto mix = [](Complex y, double fp, double fq) { return Complex(y.real() * fp, y.imag() * fq); };
  const Complex curr_z = mix(a.yeq, z[0], z[3]) * v;
  Complex curr_i, curr_p;
  if (vmag <= a.v_95) {
    curr_p = mix(y_interpolated_power(a, vmag), z[2], z[5]) * v;
    curr_i = mix(y_interpolated_current(a, vmag, v_base), z[1], z[4]) * v;
  } else if (vmag > a.v_105) {
    curr_p = mix(a.yeq105, z[2], z[5]) * v;
    curr_i = mix(a.yeq105i, z[1], z[4]) * v;
  } else {
    curr_i = std::conj(Complex(s.real() * z[1], s.imag() * z[4]) / (v / vmag * v_base));
    curr_p = std::conj(Complex(s.real() * z[2], s.imag() * z[5]) / v);
  }
  Complex curr = curr_z + curr_i + curr_p;
  if (z[6] > 0.0) curr *= 0.5 * (1.0 + std::tanh(500.0 * (vmag / v_base - z[6])));  // OpenDSS's smooth drop-out
  return curr;
}

// Models 4: P ~ (V/Vbase)^CVRwatts, Q ~ (V/Vbase)^CVRvars inside the band.
Complex exponential_current(const network::Load& l, const Admittances& a, Complex s, double v_base, Complex v,
                            double vmag) {
  const double ratio = vmag / v_base;
  const double watt_factor = l.cvr_watts != 1.0 ? std::pow(ratio, l.cvr_watts) : ratio;
  Complex curr = watt_factor > 0.0 ? std::conj(Complex(s.real() * watt_factor, 0.0) / v) : Complex{};
  if (l.cvr_vars == 2.0) curr += Complex(0.0, a.yeq.imag()) * v;
  else curr += std::conj(Complex(0.0, s.imag() * std::pow(ratio, l.cvr_vars)) / v);
  return curr;
}

}  // namespace

Complex load_piece_current(const network::Load& l, Complex s, double v_base, Complex v) {
  const Admittances a = admittances(l, s, v_base);
  const double vmag = std::abs(v);
  if (l.model == LoadModel::constant_impedance || vmag <= a.v_low) return a.yeq * v;
  if (l.model == LoadModel::zipv) return zipv_current(l, a, s, v_base, v, vmag);
  const double yq_fixed = a.yeq.imag();  // OpenDSS's YQFixed = -varBase / Vbase^2
  switch (l.model) {
    case LoadModel::constant_p_fixed_q:
    case LoadModel::constant_p_fixed_x:
      // Outside the band: P as the impedance at the band edge, Q as the nominal reactance.
      if (vmag <= a.v_95) return Complex(a.yeq95.real(), yq_fixed) * v;
      if (vmag > a.v_105) return Complex(a.yeq105.real(), yq_fixed) * v;
      if (l.model == LoadModel::constant_p_fixed_q) return std::conj(s / v);
      return std::conj(Complex(s.real(), 0.0) / v) + Complex(0.0, yq_fixed) * v;
    case LoadModel::constant_current:
      if (vmag <= a.v_95) return y_interpolated_current(a, vmag, v_base) * v;
      if (vmag > a.v_105) return a.yeq105i * v;
      return std::conj(s / (v / vmag * v_base));
    default: break;
  }
  // Models 1, 3 and 4 share OpenDSS's constant-power fallback outside the band.
  if (vmag <= a.v_95) return y_interpolated_power(a, vmag) * v;
  if (vmag > a.v_105) return a.yeq105 * v;
  switch (l.model) {
    case LoadModel::constant_p_quadratic_q: return std::conj(Complex(s.real(), 0.0) / v) + Complex(0.0, a.yeq.imag()) * v;
    case LoadModel::exponential: return exponential_current(l, a, s, v_base, v, vmag);
    default: return std::conj(s / v);
  }
}

}  // namespace nmg::powerflow
