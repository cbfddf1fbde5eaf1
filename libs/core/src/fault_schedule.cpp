#include "nmg/core/fault_schedule.h"

#include <algorithm>
#include <stdexcept>

namespace nmg {

FaultSchedule::FaultSchedule(std::vector<ProcessFault> faults) : faults_(std::move(faults)) {
  std::stable_sort(faults_.begin(), faults_.end(), [](const ProcessFault& a, const ProcessFault& b) {
    return a.target != b.target ? a.target < b.target : a.at_tick < b.at_tick;
  });
  bool dead = false;
  Tick busy_until = -1;  // end of the previous fault of this target
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const ProcessFault& f = faults_[i];
    if (i > 0 && faults_[i - 1].target != f.target) {
      dead = false;
      busy_until = -1;
    }
    const std::string who = to_string(f.target);
    if (f.at_tick < 1) throw std::invalid_argument(who + ": a fault needs a time after the first control tick");
    if (f.at_tick < busy_until) throw std::invalid_argument(who + ": faults overlap");
    switch (f.kind) {
      case ProcessFaultKind::Kill:
        if (dead) throw std::invalid_argument(who + ": killed twice without a restart");
        dead = true;
        busy_until = f.at_tick;
        break;
      case ProcessFaultKind::Restart:
        if (!dead) throw std::invalid_argument(who + ": a restart needs an earlier kill");
        if (f.at_tick <= busy_until) throw std::invalid_argument(who + ": restarted in the tick it was killed");
        dead = false;
        busy_until = f.at_tick;
        break;
      case ProcessFaultKind::Pause:
        if (dead) throw std::invalid_argument(who + ": paused while killed");
        if (f.until_tick <= f.at_tick) throw std::invalid_argument(who + ": a pause must end after it starts");
        busy_until = f.until_tick;
        break;
    }
  }
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const ProcessFault& f = faults_[i];
    if (f.kind == ProcessFaultKind::Pause) out_.push_back({f.target, f.at_tick, f.until_tick});
    if (f.kind != ProcessFaultKind::Kill) continue;
    // Sorted by target then time, and validated: a restart of the target follows its kill directly.
    const bool restarted = i + 1 < faults_.size() && faults_[i + 1].target == f.target &&
                           faults_[i + 1].kind == ProcessFaultKind::Restart;
    out_.push_back({f.target, f.at_tick, restarted ? faults_[i + 1].at_tick : kForever});
  }
}

bool FaultSchedule::out_at(ProcessId who, Tick k) const {
  return std::any_of(out_.begin(), out_.end(), [&](const OutInterval& o) { return o.who == who && k >= o.from && k < o.to; });
}

std::optional<ProcessFaultKind> FaultSchedule::leaves_at(ProcessId who, Tick k) const {
  for (const ProcessFault& f : faults_) {
    if (f.target == who && f.at_tick == k && f.kind != ProcessFaultKind::Restart) return f.kind;
  }
  return std::nullopt;
}

std::optional<Tick> FaultSchedule::returns_after(ProcessId who, Tick k) const {
  std::optional<Tick> best;
  for (const OutInterval& o : out_) {
    if (o.who == who && o.to != kForever && o.to > k && (!best || o.to < *best)) best = o.to;
  }
  return best;
}

bool FaultSchedule::restarts_at(ProcessId who, Tick k) const {
  return std::any_of(faults_.begin(), faults_.end(), [&](const ProcessFault& f) {
    return f.target == who && f.kind == ProcessFaultKind::Restart && f.at_tick == k;
  });
}

bool FaultSchedule::restarts_after(ProcessId who, Tick k) const {
  return std::any_of(faults_.begin(), faults_.end(), [&](const ProcessFault& f) {
    return f.target == who && f.kind == ProcessFaultKind::Restart && f.at_tick > k;
  });
}

}  // namespace nmg
