#include "nmg/network/network.hpp"

#include <cctype>

namespace nmg::network {

std::string to_lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

namespace {
template <class Items>
auto find_by_name(Items& items, const std::string& name) -> decltype(&items.front()) {
  const std::string key = to_lower(name);
  for (auto& item : items)
    if (item.name == key) return &item;
  return nullptr;
}
}  // namespace

const Bus* Network::find_bus(const std::string& wanted) const { return find_by_name(buses, wanted); }
Line* Network::find_line(const std::string& wanted) { return find_by_name(lines, wanted); }
Transformer* Network::find_transformer(const std::string& wanted) { return find_by_name(transformers, wanted); }
const RegulatorControl* Network::find_regulator(const std::string& wanted) const {
  return find_by_name(regulators, wanted);
}

Eigen::MatrixXcd series_impedance_ohm(const Line& line) {
  Eigen::MatrixXcd z(line.phases, line.phases);
  z.real() = line.r_ohm;
  z.imag() = line.x_ohm;
  return z;
}

}  // namespace nmg::network
