#pragma once
// Lists endpoints that have not matched their expected peers, for start-up
// failure messages.
#include <string>

namespace nmg::dds {

template <class... Lists>
std::string unmatched_report(const Lists&... lists) {
  std::string out;
  auto add = [&](const auto& e) {
    if (!e.ready()) out += " " + e.topic() + " (" + std::to_string(e.matched()) + "/" + std::to_string(e.expected()) + ")";
  };
  auto add_list = [&](const auto& list) {
    if constexpr (requires { list.begin(); }) {
      for (const auto& e : list) add(e);
    } else {
      add(list);
    }
  };
  (add_list(lists), ...);
  return out;
}

}  // namespace nmg::dds
