#include "test_networks.h"

namespace nmg::control::testing {

reference::ReferenceNmgSpec make_nmg(const std::vector<MgData>& mgs,
                                     const std::vector<std::pair<MgId, MgId>>& ties,
                                     const std::vector<std::pair<MgId, MgId>>& comm,
                                     const NetworkData& data) {
  reference::ReferenceNmgSpec spec;
  spec.network.bus_count = mgs.size();
  spec.network.v_nominal_v = paper::kVStarPeakV;
  for (std::size_t k = 0; k < mgs.size(); ++k) {
    spec.network.inverters.push_back({k, data.output_impedance_ohm});
    spec.network.loads.push_back({k, mgs[k].load_p_w, mgs[k].load_q_var});
    IbrControllerParams p;
    p.id = static_cast<MgId>(k + 1);
    p.islanded = {mgs[k].load_p_w, mgs[k].load_q_var, mgs[k].s_rated_va};
    p.q_ratio_base_var = mgs[k].s_rated_va;
    spec.ibrs.push_back(p);
  }
  for (std::size_t b = 0; b < ties.size(); ++b) {
    spec.network.branches.push_back({static_cast<std::size_t>(ties[b].first - 1),
                                     static_cast<std::size_t>(ties[b].second - 1),
                                     data.tie_impedance_ohm, static_cast<int>(b)});
    spec.breakers.push_back({ties[b].first, ties[b].second});
  }
  spec.communication_links = comm;
  return spec;
}

Eigen::MatrixXd laplacian(std::size_t n, const std::vector<std::pair<MgId, MgId>>& links) {
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (const auto& [a, b] : links) {
    const Eigen::Index i = a - 1, j = b - 1;
    l(i, i) += 1.0;
    l(j, j) += 1.0;
    l(i, j) -= 1.0;
    l(j, i) -= 1.0;
  }
  return l;
}

Eigen::MatrixXcd kron_reduce(const Eigen::MatrixXcd& y, Eigen::Index nb) {
  const Eigen::Index ns = y.rows() - nb;
  const Eigen::MatrixXcd yll = y.topLeftCorner(nb, nb);
  const Eigen::MatrixXcd ylg = y.topRightCorner(nb, ns);
  const Eigen::MatrixXcd ygl = y.bottomLeftCorner(ns, nb);
  const Eigen::MatrixXcd ygg = y.bottomRightCorner(ns, ns);
  return ygg - ygl * yll.inverse() * ylg;
}

Eigen::MatrixXcd full_admittance_all_closed(const reference::PhasorNetworkSpec& spec) {
  const auto nb = static_cast<Eigen::Index>(spec.bus_count);
  const auto ns = static_cast<Eigen::Index>(spec.inverters.size());
  Eigen::MatrixXcd y = Eigen::MatrixXcd::Zero(nb + ns, nb + ns);
  auto stamp = [&y](Eigen::Index i, Eigen::Index j, std::complex<double> adm) {
    y(i, i) += adm;
    y(j, j) += adm;
    y(i, j) -= adm;
    y(j, i) -= adm;
  };
  for (const auto& br : spec.branches) {
    stamp(static_cast<Eigen::Index>(br.from_bus), static_cast<Eigen::Index>(br.to_bus),
          1.0 / br.impedance_ohm);
  }
  for (Eigen::Index k = 0; k < ns; ++k) {
    stamp(static_cast<Eigen::Index>(spec.inverters[static_cast<std::size_t>(k)].bus), nb + k,
          1.0 / spec.inverters[static_cast<std::size_t>(k)].output_impedance_ohm);
  }
  for (const auto& load : spec.loads) {
    // Constant impedance drawing (P, Q) at V_nom: S = 1.5 |V|^2 conj(Y).
    const auto b = static_cast<Eigen::Index>(load.bus);
    y(b, b) += std::complex<double>(load.p_w, -load.q_var) /
               (1.5 * spec.v_nominal_v * spec.v_nominal_v);
  }
  return y;
}

}  // namespace nmg::control::testing
