#include "nmg/control/reference/phasor_network.h"

#include <stdexcept>

namespace nmg::control::reference {

std::complex<double> load_admittance(double p_w, double q_var, double v_nominal_v) {
  // S = c V conj(Y V) = c |V|^2 conj(Y)  =>  Y = conj(S) / (c |V|^2)
  return std::complex<double>(p_w, -q_var) /
         (kThreePhasePowerPerPeakPhasor * v_nominal_v * v_nominal_v);
}

PhasorNetwork::PhasorNetwork(PhasorNetworkSpec spec)
    : spec_(std::move(spec)), load_scale_(spec_.loads.size(), 1.0) {
  for (const InverterTerminal& inv : spec_.inverters) {
    if (inv.bus >= spec_.bus_count || inv.output_impedance_ohm == 0.0) {
      throw std::invalid_argument("PhasorNetwork: inverter bus or impedance invalid");
    }
  }
  for (const Branch& br : spec_.branches) {
    if (br.from_bus >= spec_.bus_count || br.to_bus >= spec_.bus_count ||
        br.impedance_ohm == 0.0 || br.breaker >= 64) {
      throw std::invalid_argument("PhasorNetwork: branch invalid");
    }
  }
  reduce();
}

void PhasorNetwork::set_breakers(std::uint64_t closed_mask) {
  if (closed_mask == closed_mask_) return;
  closed_mask_ = closed_mask;
  reduce();
}

void PhasorNetwork::set_load_scale(std::size_t load_index, double factor) {
  load_scale_.at(load_index) = factor;
  reduce();
}

void PhasorNetwork::reduce() {
  const auto buses = static_cast<Eigen::Index>(spec_.bus_count);
  const auto sources = static_cast<Eigen::Index>(spec_.inverters.size());
  Eigen::MatrixXcd y_ll = Eigen::MatrixXcd::Zero(buses, buses);
  Eigen::MatrixXcd y_lg = Eigen::MatrixXcd::Zero(buses, sources);
  Eigen::MatrixXcd y_gg = Eigen::MatrixXcd::Zero(sources, sources);

  for (const Branch& br : spec_.branches) {
    if (br.breaker >= 0 && (closed_mask_ >> br.breaker & 1u) == 0) continue;
    const std::complex<double> y = 1.0 / br.impedance_ohm;
    const auto f = static_cast<Eigen::Index>(br.from_bus);
    const auto t = static_cast<Eigen::Index>(br.to_bus);
    y_ll(f, f) += y;
    y_ll(t, t) += y;
    y_ll(f, t) -= y;
    y_ll(t, f) -= y;
  }
  for (std::size_t l = 0; l < spec_.loads.size(); ++l) {
    const ConstantImpedanceLoad& load = spec_.loads[l];
    const auto b = static_cast<Eigen::Index>(load.bus);
    y_ll(b, b) += load_scale_[l] * load_admittance(load.p_w, load.q_var, spec_.v_nominal_v);
  }
  for (Eigen::Index k = 0; k < sources; ++k) {
    const InverterTerminal& inv = spec_.inverters[static_cast<std::size_t>(k)];
    const std::complex<double> y = 1.0 / inv.output_impedance_ohm;
    const auto b = static_cast<Eigen::Index>(inv.bus);
    y_gg(k, k) += y;
    y_ll(b, b) += y;
    y_lg(b, k) -= y;
  }
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(y_ll);
  bus_from_sources_ = -lu.solve(y_lg);
  y_reduced_ = y_gg + y_lg.transpose() * bus_from_sources_;
}

void PhasorNetwork::solve(const Eigen::VectorXd& v_mag, const Eigen::VectorXd& delta_rad,
                          InverterFlows& out) const {
  const Eigen::Index n = y_reduced_.rows();
  Eigen::VectorXcd e(n);
  for (Eigen::Index k = 0; k < n; ++k) e(k) = std::polar(v_mag(k), delta_rad(k));
  // c E conj(Y E) is the sum_j |E_k||E_j| (G cos + B sin, G sin - B cos) form.
  const Eigen::VectorXcd s =
      kThreePhasePowerPerPeakPhasor * e.cwiseProduct((y_reduced_ * e).conjugate());
  const Eigen::VectorXcd v_bus = bus_from_sources_ * e;
  out.p_w = s.real();
  out.q_var = s.imag();
  out.pcc_v.resize(n);
  out.pcc_theta_rad.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::complex<double> v = v_bus(static_cast<Eigen::Index>(spec_.inverters[static_cast<std::size_t>(k)].bus));
    out.pcc_v(k) = std::abs(v);
    out.pcc_theta_rad(k) = std::arg(v);
  }
}

}  // namespace nmg::control::reference
