#include "wire_fault_actions.h"

#include <set>

#include "wire_rules.h"

namespace nmg::launcher {

WireFaultActions::WireFaultActions(const std::vector<WireFaultConfig>& faults, ControlClock clock, TestHosts& hosts,
                                   recording::EventLog& events)
    : faults_(faults), clock_(clock), hosts_(hosts), events_(events) {}

void WireFaultActions::on_progress(Tick k) {
  std::set<ProcessId> faulted;
  for (const auto& f : faults_) faulted.insert(f.from);
  for (ProcessId who : faulted) {
    const auto active = wire_faults_at(faults_, who, clock_.time_of(k));
    const std::string rules = wire_ruleset(hosts_.plan(), active);
    auto it = applied_.find(who);
    const bool unchanged = it == applied_.end() ? active.empty() : it->second == rules;
    if (unchanged) continue;
    dropped_[who] += hosts_.wire_drops(who);  // the table's counters go with it
    hosts_.apply_wire(who, rules);
    applied_[who] = rules;
    events_.log(k, "wire_fault", to_string(who) + ": " + std::to_string(active.size()) + " drop rule(s) in force");
  }
}

void WireFaultActions::finish(Tick k) {
  for (const auto& [who, rules] : applied_) {
    const long total = dropped_[who] + hosts_.wire_drops(who);
    events_.log(k, "wire_drops", to_string(who) + ": " + std::to_string(total) + " packets dropped on the wire");
  }
}

}  // namespace nmg::launcher
