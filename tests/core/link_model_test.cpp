#include <gtest/gtest.h>

#include <cmath>

#include "nmg/core/link_model.h"

namespace nmg {
namespace {

const ControlClock kClock{11'100'000};
const ProcessId kA{Role::Agent, 1}, kB{Role::Agent, 2}, kRelay{Role::Relay, 1};

TEST(LinkModel, ZeroLatencyArrivesTheTickAfterItWasSent) {
  const LinkModel m(1, kClock, LinkParams{});
  for (Tick s = 0; s < 100; ++s) {
    const Delivery d = m.decide(Stream::Consensus, kA, kB, s);
    EXPECT_TRUE(d.delivered);
    EXPECT_EQ(d.due_tick, s + 1);
  }
}

TEST(LinkModel, LatencyRoundsUpToWholeControlTicks) {
  // 25 ms over 11.1 ms ticks is 2.25 ticks: usable 3 ticks later.
  const LinkModel m(1, kClock, LinkParams{25 * kNsPerMilli, 0, 0.0, {}, {}});
  EXPECT_EQ(m.decide(Stream::Sync, kA, kB, 10).due_tick, 13);
  // Exactly two ticks of latency is usable exactly two ticks later.
  const LinkModel exact(1, kClock, LinkParams{2 * kClock.period_ns, 0, 0.0, {}, {}});
  EXPECT_EQ(exact.decide(Stream::Sync, kA, kB, 10).due_tick, 12);
}

TEST(LinkModel, JitterStaysWithinItsBoundsAndIsNotConstant) {
  const LinkParams p{10 * kNsPerMilli, 30 * kNsPerMilli, 0.0, {}, {}};
  const LinkModel m(7, kClock, p);
  Tick lo = 1000, hi = 0;
  for (Tick s = 0; s < 5000; ++s) {
    const Tick d = m.decide(Stream::Consensus, kA, kB, s).due_tick - s;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  // Delay in [10, 40] ms: ceil(10/11.1) = 1 to ceil(40/11.1) = 4 ticks.
  EXPECT_EQ(lo, 1);
  EXPECT_EQ(hi, 4);
}

TEST(LinkModel, LossRateMatchesTheProbabilityWithinBinomialBounds) {
  const double p = 0.3;
  const LinkModel m(42, kClock, LinkParams{0, 0, p, {}, {}});
  const int n = 100000;
  int lost = 0;
  for (Tick s = 0; s < n; ++s) lost += m.decide(Stream::Consensus, kA, kB, s).delivered ? 0 : 1;
  // 5 standard deviations of a binomial(n, p): a fair generator fails this
  // about once in 3.5 million runs.
  const double sigma = std::sqrt(n * p * (1 - p));
  EXPECT_NEAR(lost, n * p, 5 * sigma);
}

TEST(LinkModel, DrawsDependOnTheSeedTheLinkAndTheStreamButNotOnCallOrder) {
  const LinkParams p{0, 20 * kNsPerMilli, 0.5, {}, {}};
  const LinkModel m1(1, kClock, p), m1_again(1, kClock, p), m2(2, kClock, p);
  int differ_seed = 0, differ_link = 0, differ_stream = 0;
  for (Tick s = 999; s >= 0; --s) {  // reverse order on purpose
    const Delivery a = m1.decide(Stream::Consensus, kA, kB, s);
    const Delivery again = m1_again.decide(Stream::Consensus, kA, kB, s);
    EXPECT_EQ(a.delivered, again.delivered);
    EXPECT_EQ(a.due_tick, again.due_tick);
    differ_seed += a.delivered != m2.decide(Stream::Consensus, kA, kB, s).delivered;
    differ_link += a.delivered != m1.decide(Stream::Consensus, kB, kA, s).delivered;
    differ_stream += a.delivered != m1.decide(Stream::Sync, kA, kB, s).delivered;
  }
  // Independent fair coins differ about half the time.
  EXPECT_GT(differ_seed, 350);
  EXPECT_GT(differ_link, 350);
  EXPECT_GT(differ_stream, 350);
}

TEST(LinkModel, OutageLosesWhatIsSentOrArrivesInsideTheWindow) {
  const OutageWindow cut{kClock.time_of(100), kClock.time_of(200)};
  const LinkModel m(1, kClock, LinkParams{15 * kNsPerMilli, 0, 0.0, {cut}, {}});
  EXPECT_TRUE(m.decide(Stream::Sync, kA, kRelay, 90).delivered);
  EXPECT_FALSE(m.decide(Stream::Sync, kA, kRelay, 99).delivered);   // arrives at 99 + 15 ms: inside
  EXPECT_FALSE(m.decide(Stream::Sync, kA, kRelay, 150).delivered);  // sent inside
  EXPECT_TRUE(m.decide(Stream::Sync, kA, kRelay, 200).delivered);   // window end is exclusive
}

TEST(LinkModel, PerLinkParametersOverrideTheDefault) {
  LinkModel m(1, kClock, LinkParams{});
  m.set_link(kA, kB, LinkParams{0, 0, 1.0, {}, {}});
  EXPECT_FALSE(m.decide(Stream::Consensus, kA, kB, 5).delivered);
  EXPECT_TRUE(m.decide(Stream::Consensus, kB, kA, 5).delivered);
}

TEST(LinkModel, AScheduledChangeHoldsOnlyForSamplesSentInsideItsWindow) {
  const OutageWindow window{kClock.time_of(100), kClock.time_of(200)};
  LinkParams p;
  p.changes.push_back({window, 3 * kClock.period_ns, std::nullopt, 0});  // latency 3 ticks
  p.changes.push_back({window, std::nullopt, std::nullopt, kClock.period_ns});  // an agent delayed by 1 tick
  const LinkModel m(1, kClock, p);
  EXPECT_EQ(m.decide(Stream::Consensus, kA, kB, 99).due_tick, 100);
  EXPECT_EQ(m.decide(Stream::Consensus, kA, kB, 100).due_tick, 104);  // 3 + 1 ticks
  EXPECT_EQ(m.decide(Stream::Consensus, kA, kB, 199).due_tick, 203);
  EXPECT_EQ(m.decide(Stream::Consensus, kA, kB, 200).due_tick, 201);  // window end is exclusive
}

TEST(LinkModel, AScheduledLossChangeLosesAtItsOwnRate) {
  LinkParams p;
  p.changes.push_back({{kClock.time_of(1000), kClock.time_of(3000)}, std::nullopt, 0.3, 0});
  const LinkModel m(7, kClock, p);
  int before = 0, inside = 0;
  for (Tick s = 0; s < 1000; ++s) before += m.decide(Stream::Sync, kA, kB, s).delivered ? 0 : 1;
  for (Tick s = 1000; s < 3000; ++s) inside += m.decide(Stream::Sync, kA, kB, s).delivered ? 0 : 1;
  EXPECT_EQ(before, 0);
  // 2000 draws at 0.3: mean 600, sd 20.5; +-5 sd.
  EXPECT_NEAR(inside, 600, 103);
}

TEST(LinkModel, RejectsImpossibleParameters) {
  EXPECT_THROW(LinkModel(1, kClock, LinkParams{0, 0, 1.5, {}, {}}), std::invalid_argument);
  EXPECT_THROW(LinkModel(1, kClock, LinkParams{-1, 0, 0.0, {}, {}}), std::invalid_argument);
  LinkParams bad_change;
  bad_change.changes.push_back({{0, 1}, std::nullopt, 2.0, 0});
  EXPECT_THROW(LinkModel(1, kClock, bad_change), std::invalid_argument);
}

}  // namespace
}  // namespace nmg
