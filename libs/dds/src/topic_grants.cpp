#include "nmg/dds/topic_grants.h"

#include <algorithm>

#include "nmg/dds/topics.h"
#include "nmg/scenario/wiring.h"

namespace nmg::dds {

namespace {

void tidy(std::vector<std::string>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

TopicGrant topic_grant(const Scenario& s, ProcessId who) {
  const Wiring w = make_wiring(s);
  TopicGrant g;
  auto& pub = g.publish;
  auto& sub = g.subscribe;
  if (who.role != Role::Launcher) {
    pub.push_back(kProcessStatusTopic);
    sub.push_back(kRunControlTopic);
  }
  pub.push_back(heartbeat_topic(who.role));
  switch (who.role) {
    case Role::Launcher:
      pub.push_back(kRunControlTopic);
      break;
    case Role::Plant:
      pub.insert(pub.end(), {kClockTopic, kBreakerStatusTopic});
      sub.insert(sub.end(), {kProcessStatusTopic, kHeartbeatTopic});
      for (auto i : s.ibr_ids()) {
        pub.push_back(measurement_topic(i));
        sub.push_back(command_topic(i));
      }
      for (auto b : s.breaker_ids()) sub.push_back(breaker_command_topic(b));
      break;
    case Role::Agent:
      pub.insert(pub.end(), {command_topic(who.id), consensus_topic(who.id), sync_topic(who.id)});
      sub.insert(sub.end(), {kPlantHeartbeatTopic, measurement_topic(who.id)});
      for (auto j : w.comm_neighbours(who.id)) sub.push_back(consensus_topic(j));
      for (auto j : w.physical_neighbours(who.id)) sub.push_back(sync_topic(j));
      break;
    case Role::Relay:
      pub.push_back(breaker_command_topic(who.id));
      sub.insert(sub.end(), {kPlantHeartbeatTopic, kClockTopic});
      for (auto j : w.relay_inputs(who.id)) sub.push_back(sync_topic(j));
      break;
  }
  tidy(pub);
  tidy(sub);
  return g;
}

std::vector<ProcessId> run_members(const Scenario& s) {
  std::vector<ProcessId> out{{Role::Launcher, 0}, {Role::Plant, 0}};
  for (auto i : s.ibr_ids()) out.push_back({Role::Agent, i});
  for (auto b : s.breaker_ids()) out.push_back({Role::Relay, b});
  return out;
}

}  // namespace nmg::dds
