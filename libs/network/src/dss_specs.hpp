// Element definitions as OpenDSS states them, property by property, before they become
// network elements. `like=` copies one of these; the builder (network_builder.cpp) turns them
// into the model once every file has been read.
#pragma once

#include "dss_values.hpp"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace nmg::network::detail {

// Per-unit-length impedance, by sequence values or by matrices (the last one given wins,
// as in OpenDSS). Units: ohm and nF per `unit`.
struct ImpedanceSpec {
  int nphases = 3;
  LengthUnit unit = LengthUnit::none;
  bool matrix_mode = false;
  double r1 = 0.058, x1 = 0.1206, r0 = 0.1784, x0 = 0.4047, c1 = 3.4, c0 = 1.6;  // OpenDSS defaults
  Eigen::MatrixXd r, x, c;  // valid in matrix mode
  void to_matrix_mode();    // materializes r, x, c from the sequence values
  Eigen::MatrixXd r_matrix() const;
  Eigen::MatrixXd x_matrix() const;
  Eigen::MatrixXd c_matrix_nf() const;
};

struct ElementSpec {
  std::string name;      // lower case, without the class
  SourceLocation where;  // where it was created
};

struct LineCodeSpec : ElementSpec {
  ImpedanceSpec z;
  double base_frequency_hz = 0.0;  // 0: not given
};

struct LineSpec : ElementSpec {
  BusSpec bus1, bus2;
  bool has_bus1 = false, has_bus2 = false;
  ImpedanceSpec z;
  std::string linecode;
  bool impedance_from_code = false;  // the code's unit converts the length
  double length = 1.0;
  LengthUnit length_unit = LengthUnit::none;
  int phases = 3;
  bool phases_given = false;
  bool is_switch = false;
  bool closed = true;
};

// What loads and capacitors share: one bus, 1 or 3 phases, wye or delta, a rated kV.
struct ShuntElementSpec : ElementSpec {
  BusSpec bus;
  bool has_bus = false;
  int phases = 3;
  bool delta = false;
  double kv = 12.47;
};

struct LoadSpec : ShuntElementSpec {
  int model = 1;
  double kw = 10.0;
  double kvar = 0.0;
  double pf = 0.88;
  bool kvar_from_pf = true;  // OpenDSS default: kvar follows pf until kvar is given
  double vminpu = 0.95, vmaxpu = 1.05, vlowpu = 0.50;  // OpenDSS defaults
  double cvrwatts = 1.0, cvrvars = 2.0;
  std::vector<double> zipv;  // empty: not given
};

struct CapacitorSpec : ShuntElementSpec {
  double kvar = 1200.0;
};

struct WindingSpec {
  BusSpec bus;
  bool has_bus = false;
  bool delta = false;
  double kv = 12.47;
  double kva = 1000.0;
  double r_percent = 0.2;
  double tap = 1.0;
};

struct TransformerSpec : ElementSpec {
  int phases = 3;
  std::vector<WindingSpec> windings = std::vector<WindingSpec>(2);
  int active_winding = 0;  // 0-based, set by wdg=
  double xhl_percent = 7.0;
  double ppm = 1.0;
  double min_tap = 0.9, max_tap = 1.1;
  int num_taps = 32;
  std::string bank;
};

struct RegControlSpec : ElementSpec {
  std::string transformer;
  int winding = 1;
  double vreg = 120.0, band = 3.0, ptratio = 60.0, ctprim = 300.0, r = 0.0, x = 0.0;
};

struct VsourceSpec : ElementSpec {
  BusSpec bus{"sourcebus", {}};  // OpenDSS's default bus1 (the IEEE 34 and 37 files rely on it)
  int phases = 3;
  double base_kv = 115.0;
  double pu = 1.0;
  double angle_deg = 0.0;
  bool z_given = false;  // R1/X1/R0/X0 given: they win over the short-circuit levels
  double r1 = 0.0, x1 = 0.0, r0 = 0.0, x0 = 0.0;
  double mva_sc3 = 2000.0, mva_sc1 = 2100.0, x1r1 = 4.0, x0r0 = 3.0;
};

// Everything read from the files, in order of definition.
struct FeederSpec {
  std::string circuit_name;
  double base_frequency_hz = 60.0;
  std::vector<double> voltage_bases_kv;
  std::vector<LineCodeSpec> linecodes;
  std::vector<LineSpec> lines;
  std::vector<LoadSpec> loads;
  std::vector<CapacitorSpec> capacitors;
  std::vector<TransformerSpec> transformers;
  std::vector<RegControlSpec> regcontrols;
  std::vector<VsourceSpec> vsources;
};

}  // namespace nmg::network::detail
