#pragma once
// A run's test hosts (docs/deployment.md), made real: the namespaces, bridge
// and veth pairs of a HostPlan created with `ip`, wire faults applied with
// `nft`, all of it removed when the object goes. What a killed launcher left
// is removed by the next run on its domain or by `nmg clean`
// (remove_left_behind); every name starts with the run's prefix, and the
// objects are also listed in a record file under kRecordDir.
#include <optional>
#include <string>
#include <vector>

#include "host_plan.h"

namespace nmg::launcher {

inline constexpr const char* kRecordDir = "/run/nmg-hosts";

// "" when this process may make test hosts (CAP_NET_ADMIN and CAP_SYS_ADMIN,
// `ip` on the PATH, and `nft` for wire faults), else what is missing.
std::string missing_privileges(bool wire_faults);

class TestHosts {
 public:
  // Removes what killed runs left (on this domain, and on any domain no run
  // holds), then creates the plan's objects.
  explicit TestHosts(HostPlan plan);
  ~TestHosts();
  TestHosts(const TestHosts&) = delete;
  TestHosts& operator=(const TestHosts&) = delete;

  const HostPlan& plan() const { return plan_; }
  // The file a child enters with setns (Supervisor::spawn's netns).
  std::string netns_path(ProcessId who) const;
  // Replaces the host's wire table (wire_rules.h); throws if nft refuses.
  void apply_wire(ProcessId who, const std::string& ruleset);
  // Packets the host's wire table has dropped so far (0 without a table).
  long wire_drops(ProcessId who) const;

 private:
  HostPlan plan_;
};

// Removes the test hosts of `domain_id`, or of every domain whose run is gone
// (its domain lock is free) when none is given. Returns the names removed.
std::vector<std::string> remove_left_behind(std::optional<int> domain_id);

// Names of the test-host objects of `domain_id` that exist now (namespaces and links).
std::vector<std::string> existing_objects(int domain_id);

}  // namespace nmg::launcher
