#include "nmg/dds/conversions.h"

#include <concepts>
#include <type_traits>

namespace nmg::dds {

namespace {

// The plain message and its IDL twin have the same fields by the same names;
// each message's are listed once below, for both directions:
// copy(plain field, IDL field), where the IDL's accessor is the generated one.
template <class T, class U>
concept Is = std::same_as<std::remove_const_t<T>, U>;

void fields(Is<MeasurementData> auto& d, Is<msg::Measurement> auto& m, auto copy) {
  copy(d.ibr_id, m.ibr_id());
  copy(d.p_w, m.p_w());
  copy(d.q_var, m.q_var());
  copy(d.v_peak_v, m.v_peak_v());
  copy(d.omega_rad_s, m.omega_rad_s());
  copy(d.theta_rad, m.theta_rad());
}

void fields(Is<CommandData> auto& d, Is<msg::Command> auto& m, auto copy) {
  copy(d.ibr_id, m.ibr_id());
  copy(d.omega_rad_s, m.omega_rad_s());
  copy(d.v_peak_v, m.v_peak_v());
  copy(d.delta_rad, m.delta_rad());
  copy(d.unbalance_re, m.unbalance_re());
  copy(d.unbalance_im, m.unbalance_im());
}

void fields(Is<RelayedSetpointData> auto& d, Is<msg::RelayedSetpoint> auto& m, auto copy) {
  copy(d.mg_id, m.mg_id());
  copy(d.p_star_islanded_w, m.p_star_islanded_w());
  copy(d.q_star_islanded_var, m.q_star_islanded_var());
  copy(d.s_rated_va, m.s_rated_va());
}

void fields(Is<ConsensusData> auto& d, Is<msg::Consensus> auto& m, auto copy) {
  copy(d.ibr_id, m.ibr_id());
  copy(d.omega_secondary_rad_s, m.omega_secondary_rad_s());
  copy(d.q_ratio, m.q_ratio());
  copy(d.theta_rad, m.theta_rad());
  copy(d.omega_rad_s, m.omega_rad_s());
  copy(d.p_star_islanded_w, m.p_star_islanded_w());
  copy(d.q_star_islanded_var, m.q_star_islanded_var());
  copy(d.s_rated_va, m.s_rated_va());
  copy(d.relayed, m.relayed());
}

void fields(Is<SyncData> auto& d, Is<msg::SyncStatus> auto& m, auto copy) {
  copy(d.ibr_id, m.ibr_id());
  copy(d.sync_local, m.sync_local());
  copy(d.sync, m.sync());
  copy(d.theta_rad, m.theta_rad());
  copy(d.omega_rad_s, m.omega_rad_s());
}

template <class Plain, class Idl>
Plain from_idl(const Idl& m);
template <class Plain, class Idl>
void to_idl(const Plain& d, Idl& m);

// One field each way: a number as it is, a sequence element by element.
struct FromIdl {
  template <class Plain, class Idl>
  void operator()(Plain& plain, const Idl& idl) const {
    if constexpr (std::is_arithmetic_v<Plain>) {
      plain = idl;
    } else {
      plain.clear();
      for (const auto& e : idl) plain.push_back(from_idl<typename Plain::value_type>(e));
    }
  }
};

struct ToIdl {
  template <class Plain, class Idl>
  void operator()(const Plain& plain, Idl& idl) const {
    if constexpr (std::is_arithmetic_v<Plain>) {
      idl = plain;
    } else {
      idl.clear();
      for (const auto& e : plain) to_idl(e, idl.emplace_back());
    }
  }
};

template <class Plain, class Idl>
Plain from_idl(const Idl& m) {
  Plain d;
  fields(d, m, FromIdl{});
  return d;
}

template <class Plain, class Idl>
void to_idl(const Plain& d, Idl& m) {
  fields(d, m, ToIdl{});
}

}  // namespace

MeasurementData from_msg(const msg::Measurement& m) { return from_idl<MeasurementData>(m); }
void to_msg(const MeasurementData& d, msg::Measurement& m) { to_idl(d, m); }

CommandData from_msg(const msg::Command& m) { return from_idl<CommandData>(m); }
void to_msg(const CommandData& d, msg::Command& m) { to_idl(d, m); }

ConsensusData from_msg(const msg::Consensus& m) { return from_idl<ConsensusData>(m); }
void to_msg(const ConsensusData& d, msg::Consensus& m) { to_idl(d, m); }

SyncData from_msg(const msg::SyncStatus& m) { return from_idl<SyncData>(m); }
void to_msg(const SyncData& d, msg::SyncStatus& m) { to_idl(d, m); }

}  // namespace nmg::dds
