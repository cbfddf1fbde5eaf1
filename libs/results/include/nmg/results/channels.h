#pragma once
// The physical quantities of one IBR in plant.csv and where to find them.
// The EMT plant records ibr<i>_p_w, _q_var, _v_peak_v, _f_hz, _theta_rad; the
// stand-in plant only _p_w, _omega_rad_s and _theta_rad, so the frequency
// falls back to omega / 2 pi. A quantity a plant does not record has no
// channel: metrics that need it are null and plots leave it out.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "nmg/results/table.h"

namespace nmg::results {

enum class Quantity { ActivePower, Frequency, ReactivePower, Voltage, Phase };

// In the order of the paper's Fig. 6 panels.
inline constexpr std::array<Quantity, 5> kQuantities = {Quantity::ActivePower, Quantity::Frequency,
                                                        Quantity::ReactivePower, Quantity::Voltage, Quantity::Phase};

const char* unit_of(Quantity q);    // SI: W, Hz, var, V, rad
const char* symbol_of(Quantity q);  // P, f, Q, V, theta

// A recorded column and the factor that turns it into the quantity's SI unit.
struct Channel {
  std::string column;
  std::size_t index = 0;
  double factor = 1.0;

  double value(const Table& t, std::size_t row) const { return factor * t.at(row, index); }
};

std::optional<Channel> find_channel(const Table& plant, std::uint16_t ibr_id, Quantity q);

}  // namespace nmg::results
