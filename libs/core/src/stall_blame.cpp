#include "nmg/core/stall_blame.h"

#include <algorithm>

namespace nmg {

namespace {

std::vector<std::uint16_t> ids_of(IdMask m) {
  std::vector<std::uint16_t> ids;
  for (std::uint16_t id = 1; id <= kMaxIds; ++id) {
    if (mask_has(m, id)) ids.push_back(id);
  }
  return ids;
}

}  // namespace

std::vector<StallBlame> blame_stall(Tick k, IdMask waiting_agents, IdMask waiting_relays, IdMask live_agents,
                                    const std::function<std::optional<FollowerReport>(ProcessId)>& report_of) {
  std::vector<StallBlame> out;
  const auto blame = [&](ProcessId who, const std::string& reason) {
    if (std::none_of(out.begin(), out.end(), [&](const StallBlame& b) { return b.who == who; })) {
      out.push_back({who, reason});
    }
  };
  std::vector<ProcessId> waiting;
  for (auto id : ids_of(waiting_agents)) waiting.push_back({Role::Agent, id});
  for (auto id : ids_of(waiting_relays)) waiting.push_back({Role::Relay, id});
  for (const ProcessId& f : waiting) {
    const auto r = report_of(f);
    const IdMask missing = r && r->next_tick == k ? r->missing_samples_of & live_agents : 0;
    if (missing == 0) {
      blame(f, "no answer within the stall timeout");
      continue;
    }
    // Senders that have answered k wrote what f misses before their answer: it was lost.
    for (auto id : ids_of(missing & ~waiting_agents)) {
      blame({Role::Agent, id}, "a sample " + to_string(f) + " waits for never came (lost below the link model)");
    }
  }
  if (out.empty()) {
    // Only waits on senders that owe an answer themselves: a cycle no report can break.
    for (const ProcessId& f : waiting) blame(f, "no answer within the stall timeout");
  }
  return out;
}

}  // namespace nmg
