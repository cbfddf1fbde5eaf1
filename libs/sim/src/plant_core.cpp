#include "nmg/sim/plant_core.h"

namespace nmg::sim {

PlantCore::PlantCore(const Scenario& s, const Wiring& w, std::unique_ptr<PlantModel> model, EventSink events)
    : scenario_(s), model_(std::move(model)), events_(std::move(events)), ibr_ids_(s.ibr_ids()),
      breaker_ids_(s.breaker_ids()) {
  clock_.tick = 0;
  clock_.last_tick = s.last_tick();
  clock_.live_agents = w.all_agents;
  clock_.live_relays = w.all_relays;
  for (const auto& b : s.breakers) {
    if (b.initially_closed) clock_.breakers_closed |= id_bit(b.id);
    model_->set_breaker(b.id, b.initially_closed);
  }
  desired_closed_ = clock_.breakers_closed;
  open_tick();
}

void PlantCore::open_tick() {
  measurements_.clear();
  for (auto id : ibr_ids_) measurements_.push_back(model_->measure(id));
  // The last tick is recorded but not answered: the run ends there.
  if (clock_.finished()) barrier_.begin(clock_.tick, 0, 0);
  else barrier_.begin(clock_.tick, clock_.live_agents, clock_.live_relays);
}

bool PlantCore::accepts(Tick t) const {
  // Lockstep: only this tick's answers. Real time: the newest answer that
  // came, even if it was computed for an earlier tick.
  return scenario_.time.mode == ClockMode::Realtime ? t <= clock_.tick : t == clock_.tick;
}

void PlantCore::on_command(Tick t, const CommandData& c) {
  if (!accepts(t) || !mask_has(clock_.live_agents, c.ibr_id)) return;
  model_->apply_command(c);
  barrier_.answered({Role::Agent, c.ibr_id}, t);
}

void PlantCore::on_breaker_command(Tick t, std::uint16_t breaker_id, bool close) {
  if (!accepts(t) || !mask_has(clock_.live_relays, breaker_id)) return;
  if (close) desired_closed_ |= id_bit(breaker_id);
  else desired_closed_ &= ~id_bit(breaker_id);
  barrier_.answered({Role::Relay, breaker_id}, t);
}

void PlantCore::drop(ProcessId who, const std::string& reason) {
  IdMask& live = who.role == Role::Agent ? clock_.live_agents : clock_.live_relays;
  if ((who.role != Role::Agent && who.role != Role::Relay) || !mask_has(live, who.id)) return;
  live &= ~id_bit(who.id);
  barrier_.drop(who);
  if (events_) events_(clock_.tick, "process_dropped", to_string(who) + ": " + reason);
}

std::vector<BreakerChange> PlantCore::advance() {
  std::vector<BreakerChange> changes;
  for (auto id : breaker_ids_) {
    const bool want = mask_has(desired_closed_, id);
    if (want != mask_has(clock_.breakers_closed, id)) {
      model_->set_breaker(id, want);
      changes.push_back({id, want});
      if (events_) events_(clock_.tick, want ? "breaker_closed" : "breaker_opened", "breaker " + std::to_string(id));
    }
  }
  clock_.breakers_closed = desired_closed_;
  const ControlClock cc = scenario_.clock();
  model_->advance(cc.time_of(clock_.tick), cc.time_of(clock_.tick + 1));
  ++clock_.tick;
  open_tick();
  return changes;
}

std::vector<std::string> PlantCore::record_columns() const {
  auto cols = model_->record_columns();
  cols.insert(cols.end(), {"breakers_closed_mask", "live_agents_mask", "live_relays_mask"});
  return cols;
}

void PlantCore::record_values(std::vector<double>& out) const {
  model_->record_values(out);
  out.push_back(static_cast<double>(clock_.breakers_closed));
  out.push_back(static_cast<double>(clock_.live_agents));
  out.push_back(static_cast<double>(clock_.live_relays));
}

}  // namespace nmg::sim
