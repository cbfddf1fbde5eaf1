#include "nmg/network/regulators.hpp"

#include <cctype>
#include <charconv>
#include <stdexcept>

namespace nmg::network {

void set_regulator_taps(Network& network, const TapSteps& steps) {
  for (const auto& [name, step] : steps) {
    Transformer* t = nullptr;
    int winding = 0;
    if (const RegulatorControl* reg = network.find_regulator(name)) {
      t = network.find_transformer(reg->transformer);
      winding = reg->winding - 1;
    } else if ((t = network.find_transformer(name)) != nullptr) {
      // A transformer named directly: its RegControl's winding, or winding 2 without one.
      winding = 1;
      for (const RegulatorControl& r : network.regulators)
        if (r.transformer == t->name) winding = r.winding - 1;
    }
    if (t == nullptr) throw std::invalid_argument("tap for '" + name + "': no such RegControl or transformer");
    const double tap = 1.0 + step * t->tap_step_pu();
    if (tap < t->min_tap - 1e-12 || tap > t->max_tap + 1e-12)
      throw std::invalid_argument("tap for '" + name + "': step " + std::to_string(step) + " is outside [" +
                                  std::to_string(t->min_tap) + ", " + std::to_string(t->max_tap) + "]");
    t->windings[static_cast<std::size_t>(winding)].tap = tap;
  }
}

TapSteps ieee123_published_taps() { return parse_tap_steps(kIeee123PublishedTaps); }

TapSteps parse_tap_steps(std::string_view text) {
  TapSteps steps;
  std::size_t pos = 0;
  while (pos < text.size()) {
    while (pos < text.size() && (text[pos] == ',' || std::isspace(static_cast<unsigned char>(text[pos])) != 0)) ++pos;
    if (pos >= text.size()) break;
    std::size_t end = pos;
    while (end < text.size() && text[end] != ',' && std::isspace(static_cast<unsigned char>(text[end])) == 0) ++end;
    const std::string_view entry = text.substr(pos, end - pos);
    pos = end;
    const std::size_t eq = entry.find('=');
    if (eq == std::string_view::npos || eq == 0)
      throw std::invalid_argument("tap entry '" + std::string(entry) + "' is not name=step");
    const std::string_view number = entry.substr(eq + 1);
    int step = 0;
    const char* first = number.data();
    if (!number.empty() && number.front() == '+') ++first;
    const auto [last, ec] = std::from_chars(first, number.data() + number.size(), step);
    if (number.empty() || ec != std::errc() || last != number.data() + number.size())
      throw std::invalid_argument("tap entry '" + std::string(entry) + "': step is not an integer");
    steps[to_lower(std::string(entry.substr(0, eq)))] = step;
  }
  return steps;
}

}  // namespace nmg::network
