#include "nmg/dds/conversions.h"

namespace nmg::dds {

sim::MeasurementData from_msg(const msg::Measurement& m) {
  return sim::MeasurementData{m.ibr_id(), m.p_w(), m.q_var(), m.v_peak_v(), m.omega_rad_s(), m.theta_rad()};
}

void to_msg(const sim::MeasurementData& d, msg::Measurement& m) {
  m.ibr_id(d.ibr_id);
  m.p_w(d.p_w);
  m.q_var(d.q_var);
  m.v_peak_v(d.v_peak_v);
  m.omega_rad_s(d.omega_rad_s);
  m.theta_rad(d.theta_rad);
}

sim::CommandData from_msg(const msg::Command& m) {
  return sim::CommandData{m.ibr_id(), m.omega_rad_s(), m.v_peak_v(), m.delta_rad()};
}

void to_msg(const sim::CommandData& d, msg::Command& m) {
  m.ibr_id(d.ibr_id);
  m.omega_rad_s(d.omega_rad_s);
  m.v_peak_v(d.v_peak_v);
  m.delta_rad(d.delta_rad);
}

sim::ConsensusData from_msg(const msg::Consensus& m) {
  sim::ConsensusData d{m.ibr_id(), m.omega_secondary_rad_s(), m.q_ratio(), m.theta_rad(), m.omega_rad_s(),
                       m.p_star_islanded_w(), m.q_star_islanded_var(), m.s_rated_va(), {}};
  for (const msg::RelayedSetpoint& r : m.relayed()) {
    d.relayed.push_back({r.mg_id(), r.p_star_islanded_w(), r.q_star_islanded_var(), r.s_rated_va()});
  }
  return d;
}

void to_msg(const sim::ConsensusData& d, msg::Consensus& m) {
  m.ibr_id(d.ibr_id);
  m.omega_secondary_rad_s(d.omega_secondary_rad_s);
  m.q_ratio(d.q_ratio);
  m.theta_rad(d.theta_rad);
  m.omega_rad_s(d.omega_rad_s);
  m.p_star_islanded_w(d.p_star_islanded_w);
  m.q_star_islanded_var(d.q_star_islanded_var);
  m.s_rated_va(d.s_rated_va);
  m.relayed().clear();
  for (const sim::RelayedSetpointData& r : d.relayed) {
    msg::RelayedSetpoint e;
    e.mg_id(r.mg_id);
    e.p_star_islanded_w(r.p_star_islanded_w);
    e.q_star_islanded_var(r.q_star_islanded_var);
    e.s_rated_va(r.s_rated_va);
    m.relayed().push_back(e);
  }
}

sim::SyncData from_msg(const msg::SyncStatus& m) {
  return sim::SyncData{m.ibr_id(), m.sync_local(), m.sync(), m.theta_rad(), m.omega_rad_s()};
}

void to_msg(const sim::SyncData& d, msg::SyncStatus& m) {
  m.ibr_id(d.ibr_id);
  m.sync_local(d.sync_local);
  m.sync(d.sync);
  m.theta_rad(d.theta_rad);
  m.omega_rad_s(d.omega_rad_s);
}

}  // namespace nmg::dds
