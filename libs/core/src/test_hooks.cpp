#include "nmg/core/test_hooks.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace nmg {

namespace {

TestHooks::Kind kind_of(const std::string& name, const std::string& entry) {
  if (name == "hang") return TestHooks::Kind::Hang;
  if (name == "lose_consensus") return TestHooks::Kind::LoseConsensus;
  throw std::invalid_argument("NMG_TEST_HOOKS: '" + entry + "': unknown hook '" + name + "' (hang, lose_consensus)");
}

}  // namespace

TestHooks TestHooks::parse(const std::string& text) {
  TestHooks out;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string entry = text.substr(from, comma - from);
    from = comma + 1;
    if (entry.empty()) continue;
    const std::size_t colon = entry.find(':'), at = entry.find('@');
    const auto bad = [&] {
      return std::invalid_argument("NMG_TEST_HOOKS: '" + entry + "': expected <hook>:<process>@<tick>");
    };
    if (colon == std::string::npos || at == std::string::npos || at < colon || colon == 0 || at == colon + 1) throw bad();
    const std::string digits = entry.substr(at + 1);
    if (digits.empty() || digits.size() > 12 ||
        !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; })) {
      throw bad();
    }
    out.hooks_.push_back({kind_of(entry.substr(0, colon), entry), entry.substr(colon + 1, at - colon - 1),
                          static_cast<Tick>(std::stoll(digits))});
  }
  return out;
}

TestHooks TestHooks::from_environment() {
  const char* text = std::getenv("NMG_TEST_HOOKS");
  return text ? parse(text) : TestHooks{};
}

bool TestHooks::has(Kind kind, ProcessId who, Tick k) const {
  const std::string name = to_string(who);
  return std::any_of(hooks_.begin(), hooks_.end(),
                     [&](const Hook& h) { return h.kind == kind && h.tick == k && h.process == name; });
}

}  // namespace nmg
