#pragma once
// What a control law knows about a value that came from another process:
// the value, its gain in the sum, and whether it may be used. Freshness is
// decided in one place (classify_sample) with one configured maximum age, so
// that every law treats an old or lost neighbour the same way.
#include "nmg/control/units.h"

namespace nmg::control {

// The age of the newest sample of a neighbour, as the receiving process sees it.
struct SampleAge {
  bool received = false;   // at least one sample has arrived
  bool lost = false;       // liveliness / supervision declared the sender gone
  Nanoseconds age_ns = 0;  // receiver's time minus the sample's simulated time
};

enum class Freshness {
  fresh,    // received, alive, not older than the maximum age
  stale,    // received, alive, older than the maximum age
  missing,  // alive (or unknown) but nothing received yet
  lost,     // declared gone: dropped from the sums, see docs/control.md
};

constexpr Freshness classify_sample(const SampleAge& age, Nanoseconds max_age_ns) {
  if (age.lost) return Freshness::lost;
  if (!age.received) return Freshness::missing;
  // A negative age would be a sample from the future: a clock or wiring bug.
  if (age.age_ns < 0 || age.age_ns > max_age_ns) return Freshness::stale;
  return Freshness::fresh;
}

// One neighbour's term in a consensus sum: weight * (x_i - value).
struct NeighbourTerm {
  double value = 0.0;
  double weight = 0.0;  // topology indicator a_ij, b_ij or d_ij in {0, 1}
  Freshness freshness = Freshness::missing;
};

// A neighbour's boolean flag (sync_local, sync) with its freshness.
struct PeerFlag {
  bool value = false;
  Freshness freshness = Freshness::missing;
};

}  // namespace nmg::control
