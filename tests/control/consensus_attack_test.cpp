// The staged attacks on a compromised agent's consensus samples (docs/attacks.md)
// against their closed forms, on the send times of the paper's T_com schedule
// (1 s on the 11.1 ms tick grid: 0, 1.0101, 2.0091 s, ...).
#include <vector>

#include <gtest/gtest.h>

#include "nmg/control/consensus_attack.h"
#include "nmg/control/paper_parameters.h"

namespace nmg::control {
namespace {

constexpr Nanoseconds kTick = paper::kControlPeriodNs;

// The n-th consensus send time: the first tick at or after n T_com.
Nanoseconds send_time(int n) { return (n * kNsPerSecond + kTick - 1) / kTick * kTick; }

// A genuine sample whose every field says when it was sent, so a played-back one is recognizable.
ConsensusData genuine_at(Nanoseconds t) {
  const double s = to_seconds(t);
  return {.ibr_id = 4, .omega_secondary_rad_s = 0.1 * s, .q_ratio = 1.0 + s, .theta_rad = 0.01 * s,
          .omega_rad_s = 377.0 + s, .p_star_islanded_w = 1e5 * s, .q_star_islanded_var = 2e5 * s,
          .s_rated_va = 1e6 + s, .relayed = {{2, 1.0, 2.0, 3.0}}};
}

struct Sent {
  Nanoseconds t;
  ConsensusData genuine, sent;
};

// Ten seconds of samples through the attack.
std::vector<Sent> run(const ConsensusAttackParams& p) {
  ConsensusAttack attack(p);
  std::vector<Sent> out;
  for (int n = 0; n <= 10; ++n) {
    const Nanoseconds t = send_time(n);
    ConsensusData sample = genuine_at(t);
    attack.observe(t, sample);
    attack.falsify(t, sample);
    out.push_back({t, genuine_at(t), sample});
  }
  return out;
}

ConsensusAttackParams window_6_to_9(AttackKind kind, ConsensusField field, double value = 0.0) {
  return {.ibr_id = 4, .kind = kind, .field = field, .at_ns = 6 * kNsPerSecond, .until_ns = 9 * kNsPerSecond,
          .value = value};
}

bool same(const ConsensusData& a, const ConsensusData& b) {
  return a.ibr_id == b.ibr_id && a.omega_secondary_rad_s == b.omega_secondary_rad_s && a.q_ratio == b.q_ratio &&
         a.theta_rad == b.theta_rad && a.omega_rad_s == b.omega_rad_s &&
         a.p_star_islanded_w == b.p_star_islanded_w && a.q_star_islanded_var == b.q_star_islanded_var &&
         a.s_rated_va == b.s_rated_va && a.relayed.size() == b.relayed.size();
}

bool inside(Nanoseconds t) { return t >= 6 * kNsPerSecond && t < 9 * kNsPerSecond; }

TEST(ConsensusAttack, OffsetAddsExactlyItsValueToItsFieldInsideTheWindowOnly) {
  int changed = 0;
  for (const Sent& s : run(window_6_to_9(AttackKind::offset, ConsensusField::omega_secondary, 0.5))) {
    ConsensusData expected = s.genuine;
    if (inside(s.t)) {
      expected.omega_secondary_rad_s += 0.5;
      ++changed;
    }
    EXPECT_TRUE(same(s.sent, expected)) << to_seconds(s.t);
    EXPECT_EQ(s.sent.omega_secondary_rad_s, expected.omega_secondary_rad_s) << to_seconds(s.t);
  }
  EXPECT_EQ(changed, 3);  // the samples of 6.0051, 7.0041 and 8.0031 s; 9.0021 s is after
}

TEST(ConsensusAttack, ScaleMultipliesItsFieldInsideTheWindowOnly) {
  for (const Sent& s : run(window_6_to_9(AttackKind::scale, ConsensusField::q_ratio, -3.0))) {
    EXPECT_EQ(s.sent.q_ratio, inside(s.t) ? -3.0 * s.genuine.q_ratio : s.genuine.q_ratio) << to_seconds(s.t);
    EXPECT_EQ(s.sent.omega_secondary_rad_s, s.genuine.omega_secondary_rad_s);  // only its field
  }
}

TEST(ConsensusAttack, FreezeHoldsTheLastGenuineSampleSentBeforeTheWindow) {
  const Nanoseconds last_before = send_time(5);  // 5.0061 s
  for (const Sent& s : run(window_6_to_9(AttackKind::freeze, ConsensusField::all))) {
    ConsensusData expected = inside(s.t) ? genuine_at(last_before) : s.genuine;
    EXPECT_TRUE(same(s.sent, expected)) << to_seconds(s.t);
  }
}

TEST(ConsensusAttack, FreezeOfOneFieldLeavesTheOthersGenuine) {
  for (const Sent& s : run(window_6_to_9(AttackKind::freeze, ConsensusField::theta))) {
    EXPECT_EQ(s.sent.theta_rad, inside(s.t) ? genuine_at(send_time(5)).theta_rad : s.genuine.theta_rad);
    EXPECT_EQ(s.sent.omega_rad_s, s.genuine.omega_rad_s);
  }
}

TEST(ConsensusAttack, FreezeWithNothingSentBeforeHoldsTheWindowsFirstSample) {
  // An agent restarted inside the window has sent nothing before it.
  ConsensusAttack attack(window_6_to_9(AttackKind::freeze, ConsensusField::all));
  const Nanoseconds first = send_time(7), second = send_time(8);
  ConsensusData a = genuine_at(first), b = genuine_at(second);
  attack.observe(first, a);
  attack.falsify(first, a);
  attack.observe(second, b);
  attack.falsify(second, b);
  EXPECT_TRUE(same(a, genuine_at(first)));
  EXPECT_TRUE(same(b, genuine_at(first)));
}

TEST(ConsensusAttack, ReplaySendsForTheWindowsNthSampleTheNthGenuineSampleFromReplayFrom) {
  ConsensusAttackParams p = window_6_to_9(AttackKind::replay, ConsensusField::all);
  p.replay_from_ns = 2'500'000'000;
  const std::vector<Sent> sent = run(p);
  // Independently: the send indices of the recording (at or after 2.5 s) and of the window, in order.
  std::vector<int> recording, window;
  for (int n = 0; n <= 10; ++n) {
    if (send_time(n) >= p.replay_from_ns) recording.push_back(n);
    if (inside(send_time(n))) window.push_back(n);
  }
  ASSERT_EQ(window, (std::vector<int>{6, 7, 8}));
  for (std::size_t k = 0; k < window.size(); ++k) {
    EXPECT_TRUE(same(sent[window[k]].sent, genuine_at(send_time(recording[k])))) << k;
  }
  for (const Sent& s : sent) {
    if (!inside(s.t)) {
      EXPECT_TRUE(same(s.sent, s.genuine)) << to_seconds(s.t);
    }
  }
  // 6.0051 s plays 3.0081 s, the first sample at or after 2.5 s; then 4.0071 and 5.0061 s.
  EXPECT_EQ(sent[6].sent.omega_secondary_rad_s, genuine_at(send_time(3)).omega_secondary_rad_s);
  EXPECT_EQ(sent[8].sent.omega_secondary_rad_s, genuine_at(send_time(5)).omega_secondary_rad_s);
  EXPECT_EQ(sent[6].sent.relayed.size(), 1u);  // the relayed setpoints and the sender id stay
  EXPECT_EQ(sent[6].sent.ibr_id, 4);
}

TEST(ConsensusAttack, AReplayOverlappingItsRecordingPlaysGenuineSamplesNotReplayedOnes) {
  // From 5 s: the window's samples of 7.0041 and 8.0031 s play the genuine ones of 6.0051 and
  // 7.0041 s, which themselves went out replayed.
  ConsensusAttackParams p = window_6_to_9(AttackKind::replay, ConsensusField::omega_secondary);
  p.replay_from_ns = 5 * kNsPerSecond;
  const std::vector<Sent> sent = run(p);
  EXPECT_EQ(sent[6].sent.omega_secondary_rad_s, genuine_at(send_time(5)).omega_secondary_rad_s);
  EXPECT_EQ(sent[7].sent.omega_secondary_rad_s, genuine_at(send_time(6)).omega_secondary_rad_s);
  EXPECT_EQ(sent[8].sent.omega_secondary_rad_s, genuine_at(send_time(7)).omega_secondary_rad_s);
  EXPECT_EQ(sent[8].sent.q_ratio, sent[8].genuine.q_ratio);  // only its field
}

TEST(ConsensusAttack, ARedoneSendReplacesWhatTheFirstRecorded) {
  ConsensusAttack attack(window_6_to_9(AttackKind::freeze, ConsensusField::omega_secondary));
  const Nanoseconds before = send_time(5), during = send_time(6);
  ConsensusData first = genuine_at(before), redone = genuine_at(before);
  redone.omega_secondary_rad_s = 42.0;  // the redo saw another membership
  attack.observe(before, first);
  attack.observe(before, redone);
  ConsensusData sample = genuine_at(during);
  attack.observe(during, sample);
  attack.falsify(during, sample);
  EXPECT_EQ(sample.omega_secondary_rad_s, 42.0);
}

TEST(ConsensusAttack, DescribesItselfForTheEvents) {
  EXPECT_EQ(ConsensusAttack(window_6_to_9(AttackKind::offset, ConsensusField::omega_secondary, 0.5)).describe(),
            "falsify omega_secondary offset 0.5");
  ConsensusAttackParams p = window_6_to_9(AttackKind::replay, ConsensusField::all);
  p.replay_from_ns = 2 * kNsPerSecond;
  EXPECT_EQ(ConsensusAttack(p).describe(), "falsify all replay from 2 s");
}

}  // namespace
}  // namespace nmg::control
