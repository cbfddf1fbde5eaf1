#include "test_hosts.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <unistd.h>

#include "domain_lock.h"
#include "tool_process.h"
#include "wire_rules.h"

namespace nmg::launcher {

namespace fs = std::filesystem;

namespace {

constexpr const char* kNetnsDir = "/run/netns";
constexpr const char* kLinksDir = "/sys/class/net";
constexpr int kCapNetAdmin = 12;
constexpr int kCapSysAdmin = 21;

// Debian's (iproute2, nftables), not whatever a PATH puts first: these run as root.
std::string system_tool(const char* name) {
  const std::string sbin = std::string("/usr/sbin/") + name;
  return fs::exists(sbin) ? sbin : name;
}

void run_or_throw(const std::vector<std::string>& argv, const std::string& input, const std::string& what) {
  const ToolResult r = run_tool(argv, input);
  if (r.exit_code != 0) {
    throw std::runtime_error(what + " failed (exit " + std::to_string(r.exit_code) + "): " + r.output);
  }
}

bool has_capability(int cap) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("CapEff:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> cap) & 1U;
  }
  return false;
}

std::string record_path(int domain_id) { return std::string(kRecordDir) + "/nmg" + std::to_string(domain_id) + ".txt"; }

// Names in `dir` that belong to a run's test hosts, with their domain.
std::vector<std::pair<std::string, int>> names_in(const std::string& dir) {
  std::vector<std::pair<std::string, int>> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (auto d = domain_of_name(name)) out.emplace_back(name, *d);
  }
  return out;
}

// Everything of the domains in `domains`: the links first (deleting a veth
// end deletes the pair), then the namespaces. Errors are ignored: whatever
// is gone already is fine.
std::vector<std::string> remove_domains(const std::set<int>& domains) {
  std::string batch;
  std::vector<std::string> removed;
  const auto delete_all = [&](const std::string& dir, const std::string& command) {
    for (const auto& [name, d] : names_in(dir)) {
      if (!domains.count(d)) continue;
      batch += command + " " + name + "\n";
      removed.push_back(name);
    }
  };
  delete_all(kLinksDir, "link del");
  delete_all(kNetnsDir, "netns del");
  if (!batch.empty()) run_tool({system_tool("ip"), "-force", "-batch", "-"}, batch);
  std::error_code ignored;
  for (int d : domains) fs::remove(record_path(d), ignored);
  return removed;
}

}  // namespace

std::string missing_privileges(bool wire_faults) {
  if (!has_capability(kCapNetAdmin) || !has_capability(kCapSysAdmin)) {
    return "test hosts need root (CAP_NET_ADMIN to make the bridge and veth pairs, CAP_SYS_ADMIN to make and enter "
           "network namespaces); this process lacks them";
  }
  if (run_tool({system_tool("ip"), "-V"}, "").exit_code != 0) return "test hosts need `ip` (iproute2) on the PATH";
  if (wire_faults && run_tool({system_tool("nft"), "--version"}, "").exit_code != 0) {
    return "wire faults need `nft` (nftables; scripts/install_deps.sh installs it)";
  }
  return "";
}

TestHosts::TestHosts(HostPlan plan) : plan_(std::move(plan)) {
  remove_left_behind(std::nullopt);  // of killed runs on other domains
  remove_domains({plan_.domain_id});  // ours is locked by this run: whatever has its names is stale
  fs::create_directories(kRecordDir);
  {
    std::ofstream record(record_path(plan_.domain_id));
    record << "# test hosts of the nmg run on DDS domain " << plan_.domain_id << " (launcher pid " << getpid()
           << "); `nmg clean` removes them\nlink " << plan_.bridge << "\n";
    for (const auto& h : plan_.hosts) record << "link " << h.veth << "\nnetns " << h.netns << "\n";
  }
  const std::string prefix_len = "/" + std::to_string(kHostPrefixLength);
  std::string root = "link add " + plan_.bridge + " type bridge\naddr add " + plan_.bridge_address + prefix_len +
                     " dev " + plan_.bridge + "\nlink set " + plan_.bridge + " up\n";
  for (const auto& h : plan_.hosts) {
    root += "netns add " + h.netns + "\nlink add " + h.veth + " type veth peer name eth0 netns " + h.netns +
            "\nlink set " + h.veth + " master " + plan_.bridge + "\nlink set " + h.veth + " up\n";
  }
  try {
    run_or_throw({system_tool("ip"), "-batch", "-"}, root, "making the test hosts' bridge and namespaces");
    for (const auto& h : plan_.hosts) {
      // Multicast needs a route in a fresh namespace (Fast DDS joins its metatraffic group).
      run_or_throw({system_tool("ip"), "-n", h.netns, "-batch", "-"},
                   "link set lo up\naddr add " + h.address + prefix_len + " dev eth0\nlink set eth0 up\n"
                   "route add 224.0.0.0/4 dev eth0\n",
                   "addressing test host " + h.netns);
    }
  } catch (...) {
    remove_domains({plan_.domain_id});
    throw;
  }
}

TestHosts::~TestHosts() {
  try {
    remove_domains({plan_.domain_id});
  } catch (const std::exception& e) {
    // Not from a destructor: the next run or `nmg clean` removes what is left.
    std::fprintf(stderr, "nmg: warning: removing the test hosts: %s\n", e.what());
  }
}

std::string TestHosts::netns_path(ProcessId who) const {
  const TestHost& h = plan_.at(who);
  return std::string(kNetnsDir) + "/" + h.netns;
}

void TestHosts::apply_wire(ProcessId who, const std::string& ruleset) {
  const TestHost& h = plan_.at(who);
  run_or_throw({system_tool("ip"), "netns", "exec", h.netns, system_tool("nft"), "-f", "-"}, ruleset,
               "nft on test host " + h.netns);
}

long TestHosts::wire_drops(ProcessId who) const {
  const TestHost& h = plan_.at(who);
  const ToolResult r =
      run_tool({system_tool("ip"), "netns", "exec", h.netns, system_tool("nft"), "list", "table", "inet",
                wire_table(plan_)},
               "");
  return r.exit_code == 0 ? dropped_packets(r.output) : 0;
}

std::vector<std::string> remove_left_behind(std::optional<int> domain_id) {
  if (domain_id) return remove_domains({*domain_id});
  std::set<int> seen, gone;
  for (const auto& [name, d] : names_in(kLinksDir)) seen.insert(d);
  for (const auto& [name, d] : names_in(kNetnsDir)) seen.insert(d);
  for (int d : seen) {
    try {
      DomainLock lock = DomainLock::acquire(d);  // taken: no run holds the domain any more
      gone.insert(d);
    } catch (const std::runtime_error&) {
      // a live run's
    }
  }
  return remove_domains(gone);
}

std::vector<std::string> existing_objects(int domain_id) {
  std::vector<std::string> out;
  for (const auto& [name, d] : names_in(kLinksDir)) {
    if (d == domain_id) out.push_back(name);
  }
  for (const auto& [name, d] : names_in(kNetnsDir)) {
    if (d == domain_id) out.push_back(name);
  }
  return out;
}

}  // namespace nmg::launcher
