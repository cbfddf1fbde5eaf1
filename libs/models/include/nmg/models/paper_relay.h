#pragma once
// The paper's breaker relay behind the relay core: the sync flags of the
// breaker's sides, with their ages, into the Fig. 4 latch (relay_logic.h).
#include <cstdint>
#include <vector>

#include "nmg/control/overcurrent_50_51.h"
#include "nmg/control/relay_logic.h"
#include "nmg/scenario/scenario.h"
#include "nmg/sim/relay_model.h"

namespace nmg::models {

class PaperRelay final : public sim::CopyableModel<PaperRelay, sim::RelayModel> {
 public:
  PaperRelay(const Scenario& s, std::uint16_t breaker_id);

  bool step(const sim::RelayTickInput& in) override;
  std::string trip_cause() const override;

  // close, all_sides_synced, armed, current_a (largest pole), overcurrent_progress.
  std::vector<std::string> record_columns() const override;
  void record_values(std::vector<double>& out) const override;

 private:
  ControlClock clock_;
  control::RelayLogicParams params_;
  control::BreakerLatchState latch_;
  std::vector<control::RelaySideSync> sides_;  // sized once
  control::RelayLogicOutputs last_;
  std::uint16_t breaker_id_;
  control::OvercurrentParams protection_;
  control::OvercurrentState overcurrent_;
  double current_a_ = 0.0;  // this tick's largest pole RMS
  double tie_dv_pu_ = 0.0;  // this tick's side a - side b voltage, per unit
  // A trip holds the open until the clock shows the breaker open.
  bool tripping_ = false;
  double trip_current_a_ = 0.0;
};

}  // namespace nmg::models
