#pragma once
// Which consensus gains act between two IBRs (paper Sections II-B, II-C):
// a_ij, b_ij (eqs. 6-7) between communication neighbours that are
// electrically connected, d_ij (eq. 8) between communication neighbours that
// are still apart. The electrical clusters follow from the breaker states and
// the MG adjacency (each breaker joins two MGs) by union-find.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "nmg/control/units.h"

namespace nmg::control {

struct BreakerLink {
  MgId side_a = 0;
  MgId side_b = 0;
};

// Electrical clusters of MGs 1..mg_count. Allocates at construction only;
// update() recomputes in place (call it when a breaker status changes).
class ClusterMap {
 public:
  ClusterMap(std::size_t mg_count, std::vector<BreakerLink> breakers);

  // Bit b set: breakers()[b] is closed (the Clock sample's breakers_closed
  // layout). All open until the first update.
  void update(std::uint64_t breakers_closed_mask);

  bool connected(MgId a, MgId b) const;
  // A label shared by every MG of a cluster: its smallest MG id.
  MgId cluster_label(MgId mg) const;
  std::size_t mg_count() const { return label_.size(); }
  std::span<const BreakerLink> breakers() const { return breakers_; }

 private:
  std::size_t find_root(std::size_t index);

  std::vector<BreakerLink> breakers_;
  std::vector<std::size_t> parent_;  // union-find forest over MG indices (id - 1)
  std::vector<MgId> label_;
};

struct ConsensusGains {
  double a = 0.0;  // a_ij, eq. (6)
  double b = 0.0;  // b_ij, eq. (7)
  double d = 0.0;  // d_ij, eq. (8)
};

// During the soft start every gain is 0: a = b = 0 is the paper's
// decentralized black start, and d = 0 because a PCC angle of a near-zero
// voltage is not a meaningful phase to agree on.
ConsensusGains consensus_gains(bool communication_link, bool electrically_connected,
                               bool soft_start_active);

}  // namespace nmg::control
