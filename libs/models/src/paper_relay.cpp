#include "nmg/models/paper_relay.h"

#include "nmg/models/paper_params.h"
#include "nmg/models/sample_age.h"

namespace nmg::models {

PaperRelay::PaperRelay(const Scenario& s, std::uint16_t /*breaker_id*/)
    : clock_(s.clock()), params_(paper_relay_params(s)) {}

bool PaperRelay::step(const sim::RelayTickInput& in) {
  sides_.resize(in.sides.size());
  for (std::size_t j = 0; j < in.sides.size(); ++j) {
    const auto& view = in.sides[j];
    sides_[j] = {view.ibr_id, view.latest && view.latest->value.sync, sample_age(view, in.clock.tick, clock_)};
  }
  // Fig. 4's reset: the plant opened this breaker on its own (a trip) and
  // waits for the relay to answer open before it takes a close again.
  const bool opened_by_plant = mask_has(in.clock.breakers_reset, in.breaker_id);
  last_ = control::relay_logic_step(params_, latch_, control::RelayLogicInputs{sides_, opened_by_plant});
  latch_ = last_.latch;
  return last_.close_command;
}

std::vector<std::string> PaperRelay::record_columns() const { return {"close", "all_sides_synced", "armed"}; }

void PaperRelay::record_values(std::vector<double>& out) const {
  const auto flag = [](bool b) { return b ? 1.0 : 0.0; };
  out.insert(out.end(), {flag(last_.close_command), flag(last_.all_sides_synced), flag(latch_.armed)});
}

}  // namespace nmg::models
