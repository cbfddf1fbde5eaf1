#include "fault_command.h"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "launch_plan.h"
#include "nmg/core/input_error.h"
#include "nmg/core/input_file.h"
#include "nmg/recording/short_requests.h"
#include "nmg/scenario/scenario_loader.h"

namespace nmg::launcher {

namespace fs = std::filesystem;

std::string restart_request_dir(const std::string& out_dir) { return out_dir + "/requests"; }

namespace {

// The restart policy the run's launch plan gives `name` (processes.json's `plan`).
bool restartable(const nlohmann::json& table, const std::string& name) {
  const auto plan = table.find("plan");
  if (plan == table.end()) return false;
  for (const auto& e : *plan) {
    if (e.value("name", "") == name) return e.value("restart", "") == to_string(RestartPolicy::OnRequest);
  }
  return false;
}

}  // namespace

int fault_command(const FaultCommandOptions& opt) {
  check_input_folder(opt.dir, "DIR");
  const std::string table_path = opt.dir + "/processes.json";
  if (!fs::exists(table_path)) throw InputError(table_path, "(file)", "no run was started in " + opt.dir);
  const std::string table_text = read_input_file(table_path);
  nlohmann::json table;
  try {
    table = nlohmann::json::parse(table_text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(table_path, "(file)", std::string("not a process table: ") + e.what());
  }
  const auto launcher = table.find("launcher");
  if (launcher == table.end() || ::kill(launcher->get<pid_t>(), 0) != 0) {
    throw InputError(table_path, "launcher", "the run in " + opt.dir + " is not running");
  }
  if (opt.action == "short") {
    if (!opt.process.empty()) throw InputError("(command line)", "process", "a short takes no process: --bus and --phases");
    const Scenario s = load_scenario(opt.dir + "/scenario.yaml");
    const OnDemandShort r = make_on_demand_short(s, opt.short_fault, "(command line)");
    recording::write_short_request(opt.dir, r);
    std::printf("nmg: asked the plant for a short at bus %s phases %s (on demand; not reproducible)\n",
                r.fault.bus.c_str(), phases_text(r.fault).c_str());
    return 0;
  }
  const bool follower = opt.process.rfind("agent", 0) == 0 || opt.process.rfind("relay", 0) == 0;
  const auto entry = table.find(opt.process);
  if (!follower || entry == table.end()) {
    throw InputError(table_path, opt.process, "not an agent or relay of this run (agent<i>, relay<b>)");
  }
  const pid_t pid = entry->get<pid_t>();
  if (opt.action == "restart") {
    if (!restartable(table, opt.process)) throw InputError(table_path, opt.process, "only agents can be restarted");
    fs::create_directories(restart_request_dir(opt.dir));
    std::ofstream(restart_request_dir(opt.dir) + "/" + opt.process) << "\n";
    std::printf("nmg: asked the launcher to restart %s\n", opt.process.c_str());
    return 0;
  }
  const int sig = opt.action == "kill" ? SIGKILL : opt.action == "pause" ? SIGSTOP : opt.action == "resume" ? SIGCONT : 0;
  if (sig == 0) throw InputError("(command line)", "action", "must be kill, pause, resume, restart or short, not '" + opt.action + "'");
  if (::kill(pid, sig) != 0) throw InputError(table_path, opt.process, "process " + std::to_string(pid) + " is gone");
  std::printf("nmg: %s %s (pid %d)\n", opt.action.c_str(), opt.process.c_str(), pid);
  return 0;
}

}  // namespace nmg::launcher
