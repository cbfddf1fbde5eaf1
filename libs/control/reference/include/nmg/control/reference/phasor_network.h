#pragma once
// A balanced, quasi-static phasor network of ideal inverters: each inverter is
// a voltage source E_k = V_k e^{j delta_k} (the output of its droop) behind an
// output impedance, feeding buses joined by lines, some of them through
// breakers, with constant-impedance loads. All other nodes are eliminated by
// Kron reduction, leaving the admittance seen between the inverter sources:
//   Y_red = Y_GG - Y_GL Y_LL^-1 Y_LG,   V_bus = -Y_LL^-1 Y_LG E
//   P_k = c sum_j |E_k||E_j| (G_kj cos d_kj + B_kj sin d_kj)
//   Q_k = c sum_j |E_k||E_j| (G_kj sin d_kj - B_kj cos d_kj)
// with peak-phase phasors and c = 3/2, so P and Q are three-phase watts and
// vars (3 V_rms I_rms = 1.5 V_peak I_peak). The reduction is redone only when a
// breaker or a load changes.
#include <complex>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace nmg::control::reference {

inline constexpr double kThreePhasePowerPerPeakPhasor = 1.5;

struct Branch {
  std::size_t from_bus = 0;
  std::size_t to_bus = 0;
  std::complex<double> impedance_ohm;
  int breaker = -1;  // index of the breaker in series, -1 for none
};

struct ConstantImpedanceLoad {
  std::size_t bus = 0;
  double p_w = 0.0;    // three-phase, at the nominal voltage
  double q_var = 0.0;
};

struct InverterTerminal {
  std::size_t bus = 0;                        // its PCC
  std::complex<double> output_impedance_ohm;  // must be nonzero
};

struct PhasorNetworkSpec {
  std::size_t bus_count = 0;
  double v_nominal_v = 0.0;  // peak phase, sizes the load admittances
  std::vector<Branch> branches;
  std::vector<ConstantImpedanceLoad> loads;
  std::vector<InverterTerminal> inverters;
};

struct InverterFlows {
  Eigen::VectorXd p_w;
  Eigen::VectorXd q_var;
  Eigen::VectorXd pcc_v;          // |V| at each inverter's bus, peak phase
  Eigen::VectorXd pcc_theta_rad;  // its angle
};

class PhasorNetwork {
 public:
  explicit PhasorNetwork(PhasorNetworkSpec spec);

  // Bit b set: breaker b closed.
  void set_breakers(std::uint64_t closed_mask);
  void set_load_scale(std::size_t load_index, double factor);

  std::size_t inverter_count() const { return spec_.inverters.size(); }
  const Eigen::MatrixXcd& reduced_admittance() const { return y_reduced_; }
  const PhasorNetworkSpec& spec() const { return spec_; }

  // Flows for source magnitudes and angles (inverter order).
  void solve(const Eigen::VectorXd& v_mag, const Eigen::VectorXd& delta_rad,
             InverterFlows& out) const;

 private:
  void reduce();

  PhasorNetworkSpec spec_;
  std::vector<double> load_scale_;
  std::uint64_t closed_mask_ = 0;
  Eigen::MatrixXcd y_reduced_;
  Eigen::MatrixXcd bus_from_sources_;  // V_bus = bus_from_sources_ E
};

// Admittance of a constant-impedance load drawing (p, q) at v_nominal (peak phase).
std::complex<double> load_admittance(double p_w, double q_var, double v_nominal_v);

}  // namespace nmg::control::reference
