#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "nmg/results/event_order.h"

namespace nmg::results {
namespace {

std::vector<EventPlace> sorted(std::vector<EventPlace> events) {
  std::sort(events.begin(), events.end(), canonical_event_before);
  return events;
}

std::vector<std::string> labels(const std::vector<EventPlace>& events) {
  std::vector<std::string> out;
  for (const EventPlace& e : events) out.push_back(std::to_string(e.tick) + " " + e.source + ":" + std::to_string(e.line));
  return out;
}

EventPlace at(Tick tick, const std::string& source, std::size_t line) {
  return {tick, source, "events_" + source + ".jsonl", line};
}

// Events of ticks 7 and 8 from every kind of source, in their own files' order.
// The plant's line 3 is a closing record logged 100 ms late with the closing's tick 7.
std::vector<EventPlace> run_events() {
  return {at(7, "launcher", 0), at(7, "relay2", 0),  at(7, "relay10", 0), at(7, "agent10", 0), at(7, "agent2", 0),
          at(7, "agent2", 1),   at(7, "plant", 0),   at(8, "plant", 1),   at(8, "plant", 2),   at(7, "plant", 3),
          at(7, "zeta", 0),     at(7, "bench", 0),   at(8, "agent1", 0),  at(7, "agentx", 0)};
}

TEST(EventOrder, TickThenPlantAgentsRelaysByIdLauncherThenOthersByName) {
  EXPECT_EQ(labels(sorted(run_events())),
            (std::vector<std::string>{"7 plant:0", "7 plant:3", "7 agent2:0", "7 agent2:1", "7 agent10:0",
                                      "7 relay2:0", "7 relay10:0", "7 launcher:0", "7 agentx:0", "7 bench:0",
                                      "7 zeta:0", "8 plant:1", "8 plant:2", "8 agent1:0"}));
}

TEST(EventOrder, ShuffledInputOfTheSameEventsGivesTheSameOrder) {
  const std::vector<EventPlace> reference = sorted(run_events());
  std::mt19937 rng(12345);  // fixed seed: a reproducible test
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<EventPlace> shuffled = run_events();
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    EXPECT_EQ(labels(sorted(shuffled)), labels(reference));
  }
}

TEST(EventOrder, AProcessRestartedIntoItsOwnFileKeepsItsLineOrder) {
  // A restarted agent appends to the same file: within a tick, its lines rule.
  EXPECT_EQ(labels(sorted({at(5, "agent3", 9), at(5, "agent3", 4)})),
            (std::vector<std::string>{"5 agent3:4", "5 agent3:9"}));
}

}  // namespace
}  // namespace nmg::results
