#pragma once
// One breaker relay's close logic, called once per control tick.
#include <vector>

#include "nmg/sim/agent_model.h"

namespace nmg::sim {

struct RelayTickInput {
  ClockData clock;
  std::uint16_t breaker_id = 0;
  std::vector<NeighbourView<SyncData>> sides;  // IBRs of the two MGs
};

class RelayModel : public Recordable {
 public:
  // True: close (or keep closed) the breaker.
  virtual bool step(const RelayTickInput& in) = 0;
  // The last step's open is its protection operating: the plant opens the
  // breaker as a trip, whatever the latch held. Empty: no trip.
  virtual std::string trip_cause() const { return {}; }
  // As AgentModel's: for redoing a reopened tick.
  virtual std::unique_ptr<RelayModel> clone() const = 0;
  virtual void assign_from(const RelayModel& other) = 0;
};

// What a relay sends the plant each tick.
struct BreakerDecision {
  bool close = false;
  bool trip = false;
};

}  // namespace nmg::sim
