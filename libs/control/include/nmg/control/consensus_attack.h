#pragma once
// A staged attack (docs/attacks.md): an authenticated but compromised agent
// sends wrong consensus data. Applied to the sample the agent publishes, just
// before it leaves the agent core, so the agent's own control runs on its true
// state and only its neighbours are misled; the DDS run and the in-process run
// share this code, so both send the same wrong samples.
//
// A sample sent at time t inside [at, until) is changed:
//   offset  x' = x + value
//   scale   x' = x * value
//   replay  x' = the field of the agent's own genuine n-th sample sent at or
//           after replay_from, for the window's n-th sample (n from 0): the
//           recording from replay_from played again sample for sample. By
//           count, not by time: the T_com schedule's send times drift on the
//           tick grid (0, 1.0101, 2.0091 s, ...), so "t - lag" would skip one.
//   freeze  x' = the field of the last genuine sample sent before at (the first
//           one inside the window if the agent sent none before: restarted)
// Samples outside the window go out unchanged.
#include <optional>
#include <string>
#include <vector>

#include "nmg/control/units.h"
#include "nmg/core/messages.h"

namespace nmg::control {

enum class AttackKind { offset, scale, replay, freeze };
// The numeric fields of ConsensusData; `all` (replay and freeze only) takes the
// whole sample except its sender id and its relayed setpoints.
enum class ConsensusField { omega_secondary, q_ratio, theta, omega, p_star_islanded, q_star_islanded, s_rated, all };

// The scenario's names: the ConsensusData field without its unit suffix.
const std::vector<std::pair<std::string, ConsensusField>>& consensus_field_names();
std::string to_string(ConsensusField f);
std::string to_string(AttackKind k);

struct ConsensusAttackParams {
  std::uint16_t ibr_id = 0;  // the compromised agent
  AttackKind kind = AttackKind::offset;
  ConsensusField field = ConsensusField::omega_secondary;
  Nanoseconds at_ns = 0, until_ns = 0;
  double value = 0.0;              // offset (in the field's unit) or scale factor
  Nanoseconds replay_from_ns = 0;  // replay: where the recording starts, before at
};

class ConsensusAttack {
 public:
  explicit ConsensusAttack(ConsensusAttackParams params) : params_(params) {}

  // Every genuine sample the agent sends, at its send time t, before any
  // attack changes it: replay and freeze keep what they will play back. A
  // second send at one t (a redone tick) replaces the first.
  void observe(Nanoseconds t, const ConsensusData& genuine);
  // The sample sent at t as the attack changes it (unchanged outside the window).
  void falsify(Nanoseconds t, ConsensusData& sample) const;

  bool active_at(Nanoseconds t) const { return t >= params_.at_ns && t < params_.until_ns; }
  const ConsensusAttackParams& params() const { return params_; }
  // "falsify omega_secondary offset 0.5" and the like, for the run's events.
  std::string describe() const;

 private:
  struct Recorded {
    Nanoseconds t;
    ConsensusData sample;
  };
  void record(Nanoseconds t, const ConsensusData& genuine);
  const ConsensusData* source_for(Nanoseconds t) const;

  ConsensusAttackParams params_;
  // By time: freeze, the newest genuine sample before at (or the window's first);
  // replay, every genuine sample sent in [replay_from, until).
  std::vector<Recorded> recorded_;
};

// The member of ConsensusData a single-field attack changes (not for `all`).
double ConsensusData::*member_of(ConsensusField f);

}  // namespace nmg::control
