#include "fault_actions.h"

#include <csignal>
#include <fstream>
#include <sstream>
#include <string>

namespace nmg::launcher {

namespace {

// The process has stopped itself (state T in /proc/<pid>/stat).
bool stopped(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return false;
  const auto close = line.rfind(')');  // the name may hold spaces; the state follows it
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] == 'T';
}

}  // namespace

FaultActions::FaultActions(const FaultSchedule& schedule, Supervisor& sup, std::function<void(ProcessId)> respawn)
    : schedule_(schedule), sup_(sup), respawn_(std::move(respawn)) {}

void FaultActions::on_progress(Tick k) {
  const auto& faults = schedule_.faults();
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const ProcessFault& f = faults[i];
    // Two ticks early: the process must be running when the plant waits for it.
    if (f.kind != ProcessFaultKind::Pause || resumed_.count(i) || k < f.until_tick - 2) continue;
    // A SIGCONT before it has stopped itself would be lost: wait until it has.
    const auto pid = sup_.pid_of(f.target);
    if (!pid || !stopped(*pid)) continue;
    ::kill(*pid, SIGCONT);
    resumed_.insert(i);
  }
}

bool FaultActions::on_exit(const ChildExit& e, Tick k) {
  if (!e.signaled || e.signal != SIGKILL || !schedule_.restarts_after(e.who, k - 1)) return false;
  respawn_(e.who);
  return true;
}

}  // namespace nmg::launcher
