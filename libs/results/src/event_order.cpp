#include "nmg/results/event_order.h"

#include <algorithm>
#include <cctype>
#include <string_view>
#include <tuple>

namespace nmg::results {

namespace {

enum class SourceClass { Plant, Agent, Relay, Launcher, Other };

struct SourceRank {
  SourceClass cls = SourceClass::Other;
  unsigned long id = 0;
};

// "agent12" with prefix "agent": true and id 12; false if the rest is not a number.
bool numbered(std::string_view source, std::string_view prefix, unsigned long& id) {
  if (source.substr(0, prefix.size()) != prefix || source.size() == prefix.size()) return false;
  const std::string_view digits = source.substr(prefix.size());
  constexpr std::size_t kMaxDigits = 9;
  if (digits.size() > kMaxDigits) return false;
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    return false;
  id = std::stoul(std::string(digits));
  return true;
}

SourceRank rank_of(const std::string& source) {
  SourceRank r;
  if (source == "plant") r.cls = SourceClass::Plant;
  else if (source == "launcher") r.cls = SourceClass::Launcher;
  else if (numbered(source, "agent", r.id)) r.cls = SourceClass::Agent;
  else if (numbered(source, "relay", r.id)) r.cls = SourceClass::Relay;
  return r;
}

}  // namespace

bool canonical_event_before(const EventPlace& a, const EventPlace& b) {
  const SourceRank ra = rank_of(a.source), rb = rank_of(b.source);
  return std::tie(a.tick, ra.cls, ra.id, a.source, a.file, a.line) <
         std::tie(b.tick, rb.cls, rb.id, b.source, b.file, b.line);
}

}  // namespace nmg::results
