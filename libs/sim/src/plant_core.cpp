#include "nmg/sim/plant_core.h"

#include <algorithm>
#include <cstdio>

#include "nmg/sim/command_plausibility.h"

namespace nmg::sim {

namespace {

std::size_t index_of(const std::vector<std::uint16_t>& ids, std::uint16_t id) {
  return static_cast<std::size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
}

const char* why_out(ProcessFaultKind k) { return k == ProcessFaultKind::Kill ? "scheduled kill" : "scheduled pause"; }

// "short 1 at bus 60 phases abg r 0.01 ohm r_ground 0.1 ohm t 8.000000 s" (no commas: one CSV
// field); label "short 1" or "short 1 (on demand; not reproducible)".
std::string short_description(const std::string& label, const ShortCircuitConfig& f, SimTimeNs t_ns) {
  const std::string phases = phases_text(f);
  char ground[64] = "";
  if (f.grounded) std::snprintf(ground, sizeof ground, " r_ground %g ohm", f.r_ground_ohm);
  char buf[192];
  std::snprintf(buf, sizeof buf, " at bus %s phases %s r %g ohm%s t %.6f s", f.bus.c_str(), phases.c_str(), f.r_ohm,
                ground, static_cast<double>(t_ns) * 1e-9);
  return label + buf;
}

std::string on_demand_label(std::size_t k) { return "short " + std::to_string(k + 1) + " (on demand; not reproducible)"; }

}  // namespace

PlantCore::PlantCore(const Scenario& s, const Wiring& w, std::unique_ptr<PlantModel> model, EventSink events,
                     ClosingLimits table1)
    : scenario_(s), model_(std::move(model)), events_(std::move(events)), ibr_ids_(s.ibr_ids()),
      breaker_ids_(s.breaker_ids()), reset_since_(breaker_ids_.size(), 0), reset_acked_(breaker_ids_.size(), -1),
      table1_(table1), applied_send_tick_(ibr_ids_.size(), -1) {
  clock_.tick = 0;
  clock_.last_tick = s.last_tick();
  clock_.live_agents = w.all_agents;
  clock_.live_relays = w.all_relays;
  for (const auto& b : s.breakers) {
    if (b.initially_closed) clock_.breakers_closed |= id_bit(b.id);
    model_->set_breaker(b.id, b.initially_closed);
  }
  desired_closed_ = clock_.breakers_closed;
  commands_in_.reserve(ibr_ids_.size() * 2);
  breaker_answers_in_.reserve(breaker_ids_.size() * 2);
  open_tick();
}

void PlantCore::open_tick() {
  joined_agents_ = joined_relays_ = 0;
  apply_schedule();
  measurements_.clear();
  for (auto id : ibr_ids_) measurements_.push_back(model_->measure(id));
  model_->breaker_current_rms_a(clock_.breaker_current_rms_a);
  model_->breaker_side_v_pu(clock_.breaker_side_v_pu);
  model_->breaker_side_unbalance(clock_.breaker_side_unbalance);
  // The last tick is recorded but not answered: the run ends there.
  resets_before_tick_ = clock_.breakers_reset;
  publish_and_wait_for_answers();
}

// Membership at this tick: the fault schedule first (the same in every
// process), then the rejoin requests granted since the last tick.
void PlantCore::apply_schedule() {
  const FaultSchedule& f = scenario_.faults.processes;
  const Tick k = clock_.tick;
  const auto follow = [&](ProcessId who) {
    if (const auto kind = f.leaves_at(who, k)) take_out(who, why_out(*kind));
    else if (k > 0 && f.out_at(who, k - 1) && !f.out_at(who, k)) admit(who, "back by the fault schedule");
  };
  for (auto id : ibr_ids_) follow({Role::Agent, id});
  for (auto id : breaker_ids_) follow({Role::Relay, id});
  for (auto id : ibr_ids_) {
    if (mask_has(rejoin_agents_, id) && !f.out_at({Role::Agent, id}, k)) admit({Role::Agent, id}, "rejoined");
  }
  for (auto id : breaker_ids_) {
    if (mask_has(rejoin_relays_, id) && !f.out_at({Role::Relay, id}, k)) admit({Role::Relay, id}, "rejoined");
  }
  rejoin_agents_ = rejoin_relays_ = 0;
}

void PlantCore::admit(ProcessId who, const std::string& reason) {
  IdMask& live = who.role == Role::Agent ? clock_.live_agents : clock_.live_relays;
  if (mask_has(live, who.id)) return;
  live |= id_bit(who.id);
  (who.role == Role::Agent ? joined_agents_ : joined_relays_) |= id_bit(who.id);
  // Its MG's breakers, tripped when it was lost, are the relays' again, after
  // a fresh reset: no close latched while it was away counts.
  if (who.role == Role::Agent && (tripped_ & breakers_of_mg_of(who.id)) != 0) {
    const IdMask held = tripped_ & breakers_of_mg_of(who.id);
    tripped_ &= ~held;
    require_relay_reset(held);
  }
  if (events_) events_(clock_.tick, "process_joined", to_string(who) + ": " + reason);
}

void PlantCore::request_rejoin(ProcessId who) {
  const IdMask live = who.role == Role::Agent ? clock_.live_agents : clock_.live_relays;
  if (mask_has(live, who.id)) return;
  (who.role == Role::Agent ? rejoin_agents_ : rejoin_relays_) |= id_bit(who.id);
}

bool PlantCore::accepts(Tick t, std::uint32_t version) const {
  // Lockstep: only this tick's answers, at its version. Real time: the newest
  // answer that came, even if it was computed for an earlier tick.
  const bool current = t == clock_.tick && version == clock_.version;
  return scenario_.time.mode == ClockMode::Realtime ? t < clock_.tick || current : current;
}

void PlantCore::on_command(Tick t, const CommandData& c, std::uint32_t version) {
  if (!accepts(t, version) || !mask_has(clock_.live_agents, c.ibr_id)) return;
  barrier_.answered({Role::Agent, c.ibr_id}, t);
  commands_in_.emplace_back(t, c);
}

void PlantCore::on_breaker_command(Tick t, std::uint16_t breaker_id, bool close, bool trip, std::uint32_t version) {
  if (!accepts(t, version) || !mask_has(clock_.live_relays, breaker_id)) return;
  barrier_.answered({Role::Relay, breaker_id}, t);
  breaker_answers_in_.push_back({t, breaker_id, close, trip});
}

// Commands and breaker commands touch state of their own: their order between
// the two kinds never matters, and each kind keeps its arrival order.
void PlantCore::apply_answers() {
  for (const auto& [t, c] : commands_in_) apply_command(t, c);
  for (const BreakerAnswer& a : breaker_answers_in_) apply_breaker_command(a.tick, a.breaker_id, a.close, a.trip);
  commands_in_.clear();
  breaker_answers_in_.clear();
}

void PlantCore::apply_command(Tick t, const CommandData& c) {
  if (refused(c)) return;
  const ControlClock cc = scenario_.clock();
  for (const CommandDelayConfig& d : scenario_.faults.command_delays) {
    if (d.ibr_id == c.ibr_id && d.window.contains(cc.time_of(t))) {
      pending_commands_.push_back({t + std::max<Tick>(1, ceil_div(d.delay_ns, cc.period_ns)), t, c});
      return;
    }
  }
  Tick& applied = applied_send_tick_[index_of(ibr_ids_, c.ibr_id)];
  if (t <= applied) return;
  applied = t;
  model_->apply_command(c);
}

// Delayed commands due now, oldest first; one older than what the IBR already
// has is dropped, so a delay window's end never rolls a reference back.
void PlantCore::apply_due_commands() {
  std::stable_sort(pending_commands_.begin(), pending_commands_.end(),
                   [](const PendingCommand& a, const PendingCommand& b) { return a.send_tick < b.send_tick; });
  for (auto it = pending_commands_.begin(); it != pending_commands_.end();) {
    if (it->due_tick > clock_.tick) {
      ++it;
      continue;
    }
    Tick& applied = applied_send_tick_[index_of(ibr_ids_, it->command.ibr_id)];
    if (it->send_tick > applied) {
      applied = it->send_tick;
      model_->apply_command(it->command);
    }
    it = pending_commands_.erase(it);
  }
}

// A command no working controller sends is answered but never reaches the
// model; the first of each run of them is logged.
bool PlantCore::refused(const CommandData& c) {
  const std::optional<std::string> why = implausible(c, scenario_.command_limits);
  if (!why) {
    refusing_ &= ~id_bit(c.ibr_id);
    return false;
  }
  if (!mask_has(refusing_, c.ibr_id) && events_) events_(clock_.tick, "command_refused", "IBR " + std::to_string(c.ibr_id) + ": " + *why);
  refusing_ |= id_bit(c.ibr_id);
  return true;
}

std::size_t PlantCore::breaker_index(std::uint16_t breaker_id) const { return index_of(breaker_ids_, breaker_id); }

// Relays must reset these breakers' latches and answer open from the next
// clock on before a close from them counts again.
void PlantCore::require_relay_reset(IdMask breakers) {
  for (std::size_t b = 0; b < breaker_ids_.size(); ++b) {
    if (mask_has(breakers, breaker_ids_[b])) reset_since_[b] = clock_.tick + 1;
  }
  reset_pending_ |= breakers;
}

// The clock's resets, then the barrier for every live process's answer (none
// for the last tick, which is recorded but not answered).
void PlantCore::publish_and_wait_for_answers() {
  publish_resets();
  if (clock_.finished()) barrier_.begin(clock_.tick, 0, 0);
  else barrier_.begin(clock_.tick, clock_.live_agents, clock_.live_relays);
}

// The clock of this tick carries every pending reset; one asked for while
// the tick opened (a scheduled drop or rejoin) is already in it. New is
// against the previous tick's clock, also when a drop reopens this one: a
// reopened tick's resets then start where a scheduled drop's would.
void PlantCore::publish_resets() {
  const IdMask newly = reset_pending_ & ~resets_before_tick_;
  for (std::size_t b = 0; b < breaker_ids_.size(); ++b) {
    if (mask_has(newly, breaker_ids_[b])) reset_since_[b] = clock_.tick;
  }
  clock_.breakers_reset = reset_pending_;
}

void PlantCore::apply_breaker_command(Tick t, std::uint16_t breaker_id, bool close, bool trip) {
  const std::size_t b = breaker_index(breaker_id);
  const IdMask bit = id_bit(breaker_id);
  if (trip && mask_has(desired_closed_, breaker_id)) {
    protection_trips_ |= bit;
    require_relay_reset(bit);  // the agents restart their dwell; only a fresh close counts
  }
  if (!close) {
    desired_closed_ &= ~bit;
    if (mask_has(reset_pending_, breaker_id) && t >= reset_since_[b]) {
      reset_pending_ &= ~bit;
      close_refused_logged_ &= ~bit;
      reset_acked_[b] = t;
    }
    return;
  }
  if (mask_has(reset_pending_, breaker_id) || t <= reset_acked_[b]) {
    if (!mask_has(close_refused_logged_, breaker_id) && events_) {
      events_(clock_.tick, "close_refused", "breaker " + std::to_string(breaker_id) +
                                               ": opened by the plant, its relay has not reset since");
    }
    close_refused_logged_ |= bit;
    return;
  }
  if (!mask_has(tripped_, breaker_id)) desired_closed_ |= bit;
}

bool PlantCore::drop(ProcessId who, const std::string& reason) {
  const IdMask agents = clock_.live_agents, relays = clock_.live_relays;
  take_out(who, reason);
  if (agents == clock_.live_agents && relays == clock_.live_relays) return false;
  reopen_tick();
  return true;
}

// What open_tick() does after the schedule's membership, again: the resets
// the drop asked for go into this tick's clock, as a scheduled drop's do.
void PlantCore::reopen_tick() {
  ++clock_.version;
  commands_in_.clear();
  breaker_answers_in_.clear();
  publish_and_wait_for_answers();
}

void PlantCore::take_out(ProcessId who, const std::string& reason) {
  IdMask& live = who.role == Role::Agent ? clock_.live_agents : clock_.live_relays;
  if ((who.role != Role::Agent && who.role != Role::Relay) || !mask_has(live, who.id)) return;
  live &= ~id_bit(who.id);
  barrier_.drop(who);
  if (events_) events_(clock_.tick, "process_dropped", to_string(who) + ": " + reason);
  if (who.role == Role::Agent && scenario_.policies.lost_agent == LostAgentPolicy::TripBreakers) {
    trip_breakers_of(who.id);
  }
}

IdMask PlantCore::breakers_of_mg_of(std::uint16_t ibr_id) const {
  const auto& ibrs = scenario_.ibrs;
  const auto me = std::find_if(ibrs.begin(), ibrs.end(), [&](const IbrConfig& i) { return i.id == ibr_id; });
  IdMask out = 0;
  for (const auto& b : scenario_.breakers) {
    if (me != ibrs.end() && (b.mg_a == me->mg || b.mg_b == me->mg)) out |= id_bit(b.id);
  }
  return out;
}

// The lost-agent policy trip_breakers: every breaker of the IBR's MG opens at
// this tick's advance and stays open until the agent is back.
void PlantCore::trip_breakers_of(std::uint16_t ibr_id) {
  const IdMask mine = breakers_of_mg_of(ibr_id);
  tripped_ |= mine;
  desired_closed_ &= ~mine;
  // Open or not: a close its relay latched before the trip must not count.
  require_relay_reset(mine);
}

// The cluster the closing formed (MGs joined through closed breakers), its
// IBRs and their aggregate rating: what IEEE 1547 Table 5 is read for.
void PlantCore::start_closing_record(std::uint16_t breaker_id) {
  const auto& breakers = scenario_.breakers;
  const auto it = std::find_if(breakers.begin(), breakers.end(), [&](const BreakerConfig& b) { return b.id == breaker_id; });
  ClosingContext c{.breaker_id = breaker_id, .tick = clock_.tick, .mg_a = it->mg_a, .mg_b = it->mg_b,
                   .cluster_rating_va = 0.0, .cluster_ibrs = {}, .table1 = table1_};
  std::vector<std::uint16_t> mgs{it->mg_a};
  for (std::size_t k = 0; k < mgs.size(); ++k) {
    for (const BreakerConfig& b : breakers) {
      if (!mask_has(clock_.breakers_closed, b.id) || (b.mg_a != mgs[k] && b.mg_b != mgs[k])) continue;
      const std::uint16_t other = b.mg_a == mgs[k] ? b.mg_b : b.mg_a;
      if (std::find(mgs.begin(), mgs.end(), other) == mgs.end()) mgs.push_back(other);
    }
  }
  for (const IbrConfig& i : scenario_.ibrs) {
    if (std::find(mgs.begin(), mgs.end(), i.mg) == mgs.end()) continue;
    c.cluster_ibrs.push_back(i.id);
    c.cluster_rating_va += i.rating_va;
  }
  open_closings_.push_back(std::move(c));
}

// Joins the model's figures to their closing's context, oldest first; a
// closing the model has no figures for is recorded without them, at once or
// when the run ends.
void PlantCore::collect_closing_records() {
  const bool run_ending = clock_.finished();
  std::vector<ClosingMeasurement> measured;
  if (model_->measures_closings()) measured = model_->take_closing_measurements(run_ending);
  const auto finish = [&](std::vector<ClosingContext>::iterator c, const ClosingMeasurement& m) {
    ClosingRecord r = judge_closing(m, *c);
    if (events_) events_(c->tick, "breaker_closed", closing_summary(r));
    finished_closings_.push_back(std::move(r));
    open_closings_.erase(c);
  };
  for (const ClosingMeasurement& m : measured) {
    const auto c = std::find_if(open_closings_.begin(), open_closings_.end(),
                                [&](const ClosingContext& x) { return x.breaker_id == m.breaker_id; });
    if (c != open_closings_.end()) finish(c, m);
  }
  if (model_->measures_closings() && !run_ending) return;
  while (!open_closings_.empty()) {
    ClosingMeasurement none;
    none.breaker_id = open_closings_.front().breaker_id;
    none.close_time_ns = scenario_.clock().time_of(open_closings_.front().tick);
    finish(open_closings_.begin(), none);
  }
}

// The model applies and clears each short at its EMT step; the event stands at
// the tick whose period holds it, its detail gives the exact time and, at the
// clearing, what the model measured.
void PlantCore::log_shorts_between(SimTimeNs from_ns, SimTimeNs to_ns) {
  if (!events_) return;
  const std::vector<ShortCircuitConfig>& scheduled = scenario_.faults.shorts;
  for (std::size_t k = 0; k < scheduled.size(); ++k)
    log_short("short " + std::to_string(k + 1), scheduled[k], k, from_ns, to_ns);
  for (std::size_t k = 0; k < on_demand_shorts_.size(); ++k) {
    const OnDemandShortRun& r = on_demand_shorts_[k];
    log_short(on_demand_label(k), r.fault, scheduled.size() + r.point, from_ns, to_ns);
  }
}

void PlantCore::log_short(const std::string& label, const ShortCircuitConfig& f, std::size_t measurement_index,
                          SimTimeNs from_ns, SimTimeNs to_ns) {
  const auto in_period = [&](SimTimeNs t) { return t >= from_ns && t < to_ns; };
  if (in_period(f.window.start_ns)) events_(clock_.tick, "short_applied", short_description(label, f, f.window.start_ns));
  if (!in_period(f.window.end_ns)) return;
  std::string detail = short_description(label, f, f.window.end_ns);
  if (const std::optional<ShortMeasurement> m = model_->short_measurement(measurement_index))
    detail += ": " + short_summary(*m);
  events_(clock_.tick, "short_cleared", detail);
}

void PlantCore::request_short(const OnDemandShort& r) {
  const ControlClock cc = scenario_.clock();
  ShortCircuitConfig f = r.fault;
  f.window.start_ns = cc.time_of(clock_.tick);
  const SimTimeNs run_end_ns = scenario_.time.duration_ns;
  f.window.end_ns = r.duration_ns ? std::min(f.window.start_ns + *r.duration_ns, run_end_ns) : run_end_ns;
  const std::optional<std::size_t> point = fault_point_index(scenario_, f.bus);
  std::string problem;
  if (!point) problem = "bus " + f.bus + " is not one of the scenario's fault_points";
  else if (clock_.finished() || f.window.end_ns <= f.window.start_ns) problem = "the run ends first";
  else problem = model_->start_short(*point, f);
  if (!problem.empty()) {
    if (events_) events_(clock_.tick, "short_refused", "on-demand short at bus " + f.bus + " phases " + phases_text(f) + ": " + problem);
    return;
  }
  on_demand_shorts_.push_back({*point, f});
}

std::vector<BreakerChange> PlantCore::advance() {
  apply_answers();
  apply_due_commands();
  std::vector<BreakerChange> changes;
  for (auto id : breaker_ids_) {
    const bool want = mask_has(desired_closed_, id);
    if (want != mask_has(clock_.breakers_closed, id)) {
      model_->set_breaker(id, want);
      changes.push_back({id, want});
      const bool by_policy = !want && mask_has(tripped_, id);
      const bool by_protection = !want && mask_has(protection_trips_, id);
      // A closing's event waits for its record (collect_closing_records).
      if (events_ && !want) {
        const std::string cause = by_protection ? ": protection (relay " + std::to_string(id) + ")"
                                  : by_policy   ? ": lost-agent policy"
                                                : "";
        events_(clock_.tick, by_policy || by_protection ? "breaker_tripped" : "breaker_opened",
                "breaker " + std::to_string(id) + cause);
      }
    }
  }
  clock_.breakers_closed = desired_closed_;
  protection_trips_ = 0;
  for (const BreakerChange& c : changes) {
    if (c.closed) start_closing_record(c.breaker_id);
  }
  const ControlClock cc = scenario_.clock();
  model_->advance(cc.time_of(clock_.tick), cc.time_of(clock_.tick + 1));
  log_shorts_between(cc.time_of(clock_.tick), cc.time_of(clock_.tick + 1));  // with what the period measured
  ++clock_.tick;
  clock_.version = 0;
  open_tick();
  collect_closing_records();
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
