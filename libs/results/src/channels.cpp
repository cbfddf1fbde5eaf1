#include "nmg/results/channels.h"

#include <numbers>
#include <vector>

namespace nmg::results {

namespace {

struct Candidate {
  const char* suffix;
  double factor;
};

// The recorded columns of each quantity, the preferred one first.
std::vector<Candidate> candidates(Quantity q) {
  switch (q) {
    case Quantity::ActivePower: return {{"p_w", 1.0}};
    case Quantity::Frequency: return {{"f_hz", 1.0}, {"omega_rad_s", 0.5 / std::numbers::pi}};
    case Quantity::ReactivePower: return {{"q_var", 1.0}};
    case Quantity::Voltage: return {{"v_peak_v", 1.0}};
    case Quantity::Phase: return {{"theta_rad", 1.0}};
  }
  return {};
}

}  // namespace

const char* unit_of(Quantity q) {
  switch (q) {
    case Quantity::ActivePower: return "W";
    case Quantity::Frequency: return "Hz";
    case Quantity::ReactivePower: return "var";
    case Quantity::Voltage: return "V";
    case Quantity::Phase: return "rad";
  }
  return "";
}

const char* symbol_of(Quantity q) {
  switch (q) {
    case Quantity::ActivePower: return "P";
    case Quantity::Frequency: return "f";
    case Quantity::ReactivePower: return "Q";
    case Quantity::Voltage: return "V";
    case Quantity::Phase: return "theta";
  }
  return "";
}

std::optional<Channel> find_channel(const Table& plant, std::uint16_t ibr_id, Quantity q) {
  for (const Candidate& c : candidates(q)) {
    const std::string name = "ibr" + std::to_string(ibr_id) + "_" + c.suffix;
    if (const auto index = plant.column(name)) return Channel{name, *index, c.factor};
  }
  return std::nullopt;
}

}  // namespace nmg::results
