#include "nmg/sim/standin.h"

#include <algorithm>
#include <cmath>

namespace nmg::sim {

namespace {
double wrap(double a) { return std::remainder(a, 2.0 * 3.141592653589793); }
}  // namespace

StandinPlant::StandinPlant(const Scenario& s) : cfg_(s.standin), breakers_(s.breakers) {
  for (const auto& i : s.ibrs) {
    const double load = cfg_.load_w_base * (1.0 + 0.1 * i.id);
    ibrs_.push_back(Ibr{i.id, i.mg, load, 0.1 * i.id, kNominalOmega, kNominalVPeak,
                        CommandData{i.id, kNominalOmega, kNominalVPeak, 0.0}});
  }
}

void StandinPlant::set_breaker(std::uint16_t breaker_id, bool closed) {
  const auto was = closed_.find(breaker_id);
  const bool was_closed = was != closed_.end() && was->second;
  if (closed && !was_closed) {
    for (const auto& b : breakers_)
      if (b.id == breaker_id) closings_.push_back(start_closing(b));  // P before closing
  }
  if (!closed && was_closed) {
    for (auto& c : closings_) {
      if (c.running && c.record.breaker_id == breaker_id) c.running = false;  // a reopening ends the window
    }
  }
  closed_[breaker_id] = closed;
}

const StandinPlant::Ibr* StandinPlant::ibr_in(std::uint16_t mg) const {
  const auto it = std::find_if(ibrs_.begin(), ibrs_.end(), [&](const Ibr& i) { return i.mg == mg; });
  return it == ibrs_.end() ? nullptr : &*it;
}

StandinPlant::Closing StandinPlant::start_closing(const BreakerConfig& b) const {
  Closing c;
  c.record.breaker_id = b.id;
  c.record.close_time_ns = t_ns_;
  const Ibr* a = ibr_in(b.mg_a);
  const Ibr* other = ibr_in(b.mg_b);
  if (a && other) {
    double deg = wrap(a->theta_rad - other->theta_rad) * 180.0 / 3.141592653589793;
    if (deg <= -180.0) deg += 360.0;
    c.record.angle_diff_deg.fill(deg);
    c.record.angle_pos_seq_deg = deg;  // balanced: every pole and the positive sequence agree
    c.record.voltage_diff_pct.fill((a->v_peak_v - other->v_peak_v) / kNominalVPeak * 100.0);
    c.record.voltage_diff_pos_seq_pct = c.record.voltage_diff_pct[0];
    c.record.slip_hz = (a->omega_rad_s - other->omega_rad_s) / (2.0 * 3.141592653589793);
  }
  for (const auto& i : ibrs_) {
    c.record.p_swing_w.emplace_back(i.id, 0.0);
    c.p_at_close_w.push_back(p_of(i));
  }
  return c;
}

std::vector<ClosingMeasurement> StandinPlant::take_closing_measurements(bool run_ending) {
  std::vector<ClosingMeasurement> out;
  std::erase_if(closings_, [&](const Closing& c) {
    if (c.running && !run_ending) return false;
    out.push_back(c.record);
    return true;
  });
  return out;
}

void StandinPlant::apply_command(const CommandData& command) {
  for (auto& i : ibrs_) {
    if (i.id == command.ibr_id) i.command = command;
  }
}

double StandinPlant::p_of(const Ibr& i) const {
  double p = i.load_w;
  for (const auto& b : breakers_) {
    const auto closed = closed_.find(b.id);
    if (closed == closed_.end() || !closed->second || (b.mg_a != i.mg && b.mg_b != i.mg)) continue;
    const auto other_mg = b.mg_a == i.mg ? b.mg_b : b.mg_a;
    for (const auto& j : ibrs_) {
      if (j.mg == other_mg) p += cfg_.coupling_w_per_rad * std::sin(i.theta_rad - j.theta_rad);
    }
  }
  return p;
}

void StandinPlant::advance(SimTimeNs t_from, SimTimeNs t_to) {
  const double dt = static_cast<double>(t_to - t_from) * 1e-9;
  for (auto& i : ibrs_) {
    i.omega_rad_s = i.command.omega_rad_s;
    i.v_peak_v = i.command.v_peak_v;
    i.theta_rad = wrap(i.theta_rad + (i.omega_rad_s - kNominalOmega) * dt);
  }
  t_ns_ = t_to;
  for (auto& c : closings_) {
    if (!c.running) continue;
    for (std::size_t k = 0; k < ibrs_.size(); ++k) {
      double& swing = c.record.p_swing_w[k].second;
      swing = std::max(swing, std::abs(p_of(ibrs_[k]) - c.p_at_close_w[k]));
    }
    c.record.window_ns = t_ns_ - c.record.close_time_ns;
    c.running = c.record.window_ns < kClosingWindowNs;
  }
}

MeasurementData StandinPlant::measure(std::uint16_t ibr_id) const {
  for (const auto& i : ibrs_) {
    if (i.id == ibr_id) return MeasurementData{i.id, p_of(i), 0.5 * i.load_w, i.v_peak_v, i.omega_rad_s, i.theta_rad};
  }
  return MeasurementData{ibr_id, 0, 0, 0, 0, 0};
}

std::vector<std::string> StandinPlant::record_columns() const {
  std::vector<std::string> c;
  for (const auto& i : ibrs_) {
    const std::string p = "ibr" + std::to_string(i.id) + "_";
    c.insert(c.end(), {p + "p_w", p + "omega_rad_s", p + "theta_rad"});
  }
  return c;
}

void StandinPlant::record_values(std::vector<double>& out) const {
  for (const auto& i : ibrs_) out.insert(out.end(), {p_of(i), i.omega_rad_s, i.theta_rad});
}

StandinAgent::StandinAgent(const Scenario& s, std::uint16_t /*ibr_id*/)
    : cfg_(s.standin),
      dt_s_(static_cast<double>(s.time.control_period_ns) * 1e-9),
      p_star_w_(s.standin.load_w_base) {}  // all alike: unequal loads pull the frequencies apart

AgentTickOutput StandinAgent::step(const AgentTickInput& in) {
  const auto& m = in.measurement;
  double consensus_sum = 0.0, phase_pull = 0.0;
  for (const auto& n : in.consensus) {
    if (!n.live || !n.latest) continue;
    consensus_sum += omega_secondary_ - n.latest->value.omega_secondary_rad_s;
    phase_pull += wrap(m.theta_rad - n.latest->value.theta_rad);
  }
  omega_secondary_ += dt_s_ * cfg_.consensus_gain * (-(m.omega_rad_s - kNominalOmega) - consensus_sum);
  omega_cmd_ = kNominalOmega - cfg_.droop_rad_s_per_w * (m.p_w - p_star_w_) + omega_secondary_ -
               cfg_.consensus_gain * phase_pull;
  sync_local_ = std::abs(m.omega_rad_s - kNominalOmega) < cfg_.sync_tolerance_rad_s;
  bool neighbours_synced = true;
  for (const auto& n : in.sync) {
    if (n.live) neighbours_synced = neighbours_synced && n.latest && n.latest->value.sync_local;
  }
  sync_ = sync_local_ && neighbours_synced;
  AgentTickOutput out;
  out.command = CommandData{m.ibr_id, omega_cmd_, kNominalVPeak, 0.0};
  out.consensus = ConsensusData{.ibr_id = m.ibr_id, .omega_secondary_rad_s = omega_secondary_, .q_ratio = 0.0,
                                .theta_rad = m.theta_rad, .omega_rad_s = m.omega_rad_s, .p_star_islanded_w = p_star_w_,
                                .q_star_islanded_var = 0.0, .s_rated_va = 1.0e6, .relayed = {}};
  out.sync = SyncData{m.ibr_id, sync_local_, sync_, m.theta_rad, m.omega_rad_s};
  return out;
}

std::vector<std::string> StandinAgent::record_columns() const {
  return {"omega_secondary_rad_s", "omega_cmd_rad_s", "sync_local", "sync"};
}

void StandinAgent::record_values(std::vector<double>& out) const {
  out.insert(out.end(), {omega_secondary_, omega_cmd_, sync_local_ ? 1.0 : 0.0, sync_ ? 1.0 : 0.0});
}

bool StandinRelay::step(const RelayTickInput& in) {
  bool all = !in.sides.empty();
  for (const auto& s : in.sides) all = all && s.live && s.latest && s.latest->value.sync;
  // Latch: set once both sides are synced; reset when the plant opened the
  // breaker on its own (a trip), as the Fig. 4 latch does.
  if (mask_has(in.clock.breakers_reset, in.breaker_id)) closed_ = false;
  else closed_ = closed_ || all;
  return closed_;
}

}  // namespace nmg::sim
