#pragma once
// The plant's nominal frequency and V* (480 V line-to-line, as peak phase
// volts): the stand-in's, and through the inverters' rating the EMT plant's.
// What the plant's command limits and nmg validate's f* check are measured
// against.
namespace nmg::sim {

inline constexpr double kNominalOmega = 2.0 * 3.141592653589793 * 60.0;
inline constexpr double kNominalVPeak = 480.0 * 1.4142135623730951 / 1.7320508075688772;

}  // namespace nmg::sim
