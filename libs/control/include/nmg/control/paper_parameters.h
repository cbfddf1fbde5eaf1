#pragma once
// The numbers of the paper (Table I "Proposed work", Table II, Sections III-IV)
// and of the brief's table for what the paper leaves open. Each Params struct
// takes its defaults from here, so a value has one source; docs/control.md
// lists them with their provenance.
#include <numbers>

#include "nmg/control/units.h"

namespace nmg::control::paper {

// Table II.
inline constexpr double kFStarHz = 60.0;
inline constexpr double kOmegaStarRadS = 2.0 * std::numbers::pi * kFStarHz;
inline constexpr double kVStarPeakV = 480.0 * std::numbers::sqrt2 * std::numbers::inv_sqrt3;
inline constexpr double kDroopMRadSPerW = 1.0e-6;
inline constexpr double kDroopNVPerVar = 48.0 * std::numbers::sqrt2 * std::numbers::inv_sqrt3 / 1.0e6;
inline constexpr Nanoseconds kCommunicationPeriodNs = 1 * kNsPerSecond;  // T_com
inline constexpr double kXi = 0.05;
// Table II's edge weights a_ij, b_ij, d_ij are 0 or 1: a present edge counts
// once, in the SI units of eqs. (6)-(8) (b: V per unit Q ratio, d: 1/s).
inline constexpr double kEdgeGainA = 1.0;
inline constexpr double kEdgeGainBV = 1.0;
inline constexpr double kEdgeGainDPerS = 1.0;
// Section IV: primary and secondary control step (22.2 ms is unstable there).
inline constexpr Nanoseconds kControlPeriodNs = 11'100'000;
// Section IV: V* ramps from 0 to nominal in 0.5 s.
inline constexpr Nanoseconds kSoftStartRampNs = 500 * kNsPerMilli;

// Table I, "Proposed work".
inline constexpr double kSyncMaxFrequencyErrorHz = 0.01;
inline constexpr double kSyncMaxVoltageErrorFraction = 0.01;
inline constexpr double kSyncMaxPhaseSumDeg = 2.5;

}  // namespace nmg::control::paper

namespace nmg::control::brief {

// BRIEF.md section 3, values the paper does not give.
inline constexpr double kDapiKS = 1.7;         // k_i, Simpson-Porco reproduction
inline constexpr double kDapiEta = 1.0;        // eta_i, same
inline constexpr double kDapiKappaS = 0.1;     // kappa_i, chosen (kappa = 1 gives 20 s)
inline constexpr double kRatedPowerVa = 1.0e6; // m, n read as per 1 MW / 1 MVAr
inline constexpr Nanoseconds kSyncDwellNs = 1 * kNsPerSecond;  // GridLAB-D holds 1.2 s

}  // namespace nmg::control::brief
