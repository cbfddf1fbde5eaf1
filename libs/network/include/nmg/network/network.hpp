// The electrical network as plain data, built from an OpenDSS feeder (opendss_reader.hpp).
//
// Everything is in SI units at the base frequency, and every quantity says its unit in its
// name. Phases are explicit: an element's terminal lists, conductor by conductor, the bus node
// it connects to (node 0 is the ground reference, nodes 1, 2, 3 are the phases, 4+ neutrals).
// The phasor power flow (libs/powerflow), the EMT solver and the export-network JSON are all
// built from this structure, so it holds no solver state. See docs/network.md.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace nmg::network {

// A bus with the nodes that some element connects to (sorted, without node 0).
struct Bus {
  std::string name;             // lower case: OpenDSS bus names are case-insensitive
  std::vector<int> nodes;       // e.g. {1, 2, 3} or {3}
  double base_kv_ll = 0.0;      // nominal line-to-line voltage (kV); line-to-neutral base is this / sqrt(3)
};

// One end of an element: the bus and, per conductor, the node it lands on (0 = ground).
struct Terminal {
  std::string bus;
  std::vector<int> nodes;
};

// Ideal three-phase (or n-phase) source E behind a series impedance, wye-grounded.
struct VoltageSource {
  std::string name;
  Terminal terminal;            // phases conductors
  double base_kv_ll = 0.0;
  double pu = 1.0;
  double angle_deg = 0.0;       // angle of phase 1; phase k lags by (k-1) * 360 / phases degrees
  Eigen::MatrixXcd z_ohm;       // phases x phases series impedance
};

// A line section (or a switch modelled as one): coupled pi section for its whole length.
struct Line {
  std::string name;
  Terminal from;                // bus1, one node per phase
  Terminal to;                  // bus2
  int phases = 3;
  std::optional<double> length_m;  // real length; absent when the data gives no length unit
  Eigen::MatrixXd r_ohm;        // series resistance of the whole section, phases x phases
  Eigen::MatrixXd x_ohm;        // series reactance at the base frequency
  Eigen::MatrixXd c_farad;      // total shunt capacitance; half sits at each end
  bool is_switch = false;       // OpenDSS switch=y
  bool closed = true;           // false after an OpenDSS `Open` command
  std::string linecode;         // empty when the impedances were given on the line itself
};

enum class Connection { wye, delta };

// OpenDSS's load models (Load `model=`), numbered as OpenDSS numbers them. How each draws its
// current: libs/powerflow load_models.hpp and docs/network.md.
enum class LoadModel {
  constant_power = 1,          // constant P + jQ
  constant_impedance = 2,      // constant Z
  constant_p_quadratic_q = 3,  // constant P, Q as a constant reactance ("motor")
  exponential = 4,             // P ~ V^CVRwatts, Q ~ V^CVRvars
  constant_current = 5,        // constant |I| at the voltage's angle
  constant_p_fixed_q = 6,      // constant P, Q fixed at its nominal value
  constant_p_fixed_x = 7,      // constant P, Q from a reactance fixed at the nominal value
  zipv = 8,                    // ZIP mix given by ZIPV, with a low-voltage cut-off
};

// One two-terminal piece of a load or capacitor: between two nodes of its bus (to_node 0 = ground).
struct LoadPhase {
  int from_node = 0;
  int to_node = 0;
  double p_w = 0.0;             // at the rated voltage
  double q_var = 0.0;
  double v_rated_v = 0.0;       // voltage across this piece at which p_w, q_var hold
};

struct Load {
  std::string name;
  std::string bus;
  int phases = 1;
  Connection connection = Connection::wye;
  LoadModel model = LoadModel::constant_power;
  // OpenDSS's voltage band: inside [vmin_pu, vmax_pu] the model holds; outside it the load turns
  // into an impedance, and below vlow_pu into its nominal admittance (OpenDSS defaults).
  double vmin_pu = 0.95;
  double vmax_pu = 1.05;
  double vlow_pu = 0.50;
  double cvr_watts = 1.0;       // model 4 exponents (OpenDSS defaults)
  double cvr_vars = 2.0;
  std::array<double, 7> zipv{};  // model 8: Z, I, P fractions of P, then of Q, then the cut-off pu
  double kv_rated = 0.0;        // as in the data: element voltage for 1 phase, line-to-line otherwise
  double p_w = 0.0;             // total
  double q_var = 0.0;
  std::vector<LoadPhase> pieces;  // per phase (wye) or per phase pair (delta)
};

struct ShuntPhase {
  int from_node = 0;
  int to_node = 0;
  double b_siemens = 0.0;       // susceptance at the base frequency (positive = capacitive)
};

struct Capacitor {
  std::string name;
  std::string bus;
  int phases = 3;
  Connection connection = Connection::wye;
  double kvar_rated = 0.0;      // total, at kv_rated
  double kv_rated = 0.0;
  std::vector<ShuntPhase> pieces;
};

struct Winding {
  Terminal terminal;            // phases + 1 conductors; the last is the wye neutral
  Connection connection = Connection::wye;
  double kv_rated = 0.0;        // OpenDSS kV: line-to-line for 2-3 phases, winding voltage for 1 phase
  double kva_rated = 0.0;
  double r_percent = 0.0;       // on the winding's kVA base
  double tap = 1.0;             // per-unit turns of this winding (regulator position)
};

// Two-winding transformer or voltage-regulator transformer (per-phase leakage impedance).
struct Transformer {
  std::string name;
  int phases = 3;
  std::vector<Winding> windings;  // exactly two
  double xhl_percent = 0.0;     // leakage reactance on winding 1's kVA base
  double ppm_antifloat = 0.0;   // OpenDSS shunt to ground, ppm of the winding admittance base
  double min_tap = 0.9;
  double max_tap = 1.1;
  int num_taps = 32;            // tap step = (max_tap - min_tap) / num_taps
  std::string bank;             // informational (OpenDSS bank=)
  double tap_step_pu() const { return (max_tap - min_tap) / num_taps; }
};

// OpenDSS RegControl: which transformer winding it drives. The power flow does not run the
// control loop: taps are set by the caller (regulators.hpp).
struct RegulatorControl {
  std::string name;
  std::string transformer;
  int winding = 1;              // 1-based
  double vreg_v = 120.0;        // on the PT secondary
  double band_v = 3.0;
  double pt_ratio = 60.0;
  double ct_primary_a = 300.0;
  double r_v = 0.0;             // line drop compensator, volts on the 120 V base
  double x_v = 0.0;
};

struct Network {
  std::string name;
  double base_frequency_hz = 60.0;
  std::vector<double> voltage_bases_kv;  // OpenDSS Set VoltageBases (line-to-line)
  std::vector<Bus> buses;                // in order of first appearance
  std::vector<VoltageSource> sources;
  std::vector<Line> lines;
  std::vector<Load> loads;
  std::vector<Capacitor> capacitors;
  std::vector<Transformer> transformers;
  std::vector<RegulatorControl> regulators;

  // Lookups by case-insensitive name; nullptr when absent.
  const Bus* find_bus(const std::string& wanted) const;
  Line* find_line(const std::string& wanted);
  Transformer* find_transformer(const std::string& wanted);
  const RegulatorControl* find_regulator(const std::string& wanted) const;
};

// Series impedance of a whole line section, ohms.
Eigen::MatrixXcd series_impedance_ohm(const Line& line);

std::string to_lower(std::string text);

}  // namespace nmg::network
