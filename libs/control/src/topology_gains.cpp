#include "nmg/control/topology_gains.h"

#include <numeric>
#include <stdexcept>

namespace nmg::control {

ClusterMap::ClusterMap(std::size_t mg_count, std::vector<BreakerLink> breakers)
    : breakers_(std::move(breakers)), parent_(mg_count), label_(mg_count) {
  for (const BreakerLink& link : breakers_) {
    if (link.side_a < 1 || link.side_a > mg_count || link.side_b < 1 || link.side_b > mg_count) {
      throw std::invalid_argument("ClusterMap: breaker side outside 1..mg_count");
    }
  }
  if (breakers_.size() > 64) throw std::invalid_argument("ClusterMap: at most 64 breakers");
  update(0);
}

std::size_t ClusterMap::find_root(std::size_t index) {
  while (parent_[index] != index) {
    parent_[index] = parent_[parent_[index]];  // path halving
    index = parent_[index];
  }
  return index;
}

void ClusterMap::update(std::uint64_t breakers_closed_mask) {
  std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  for (std::size_t b = 0; b < breakers_.size(); ++b) {
    if ((breakers_closed_mask >> b & 1u) == 0) continue;
    const std::size_t ra = find_root(breakers_[b].side_a - 1u);
    const std::size_t rb = find_root(breakers_[b].side_b - 1u);
    // The smaller index becomes the root, so the root is the cluster's smallest id.
    if (ra < rb) parent_[rb] = ra;
    else if (rb < ra) parent_[ra] = rb;
  }
  for (std::size_t i = 0; i < label_.size(); ++i) {
    label_[i] = static_cast<MgId>(find_root(i) + 1u);
  }
}

bool ClusterMap::connected(MgId a, MgId b) const { return cluster_label(a) == cluster_label(b); }

MgId ClusterMap::cluster_label(MgId mg) const { return label_.at(mg - 1u); }

ConsensusGains consensus_gains(bool communication_link, bool electrically_connected,
                               bool soft_start_active) {
  if (!communication_link || soft_start_active) return {};
  if (electrically_connected) return {1.0, 1.0, 0.0};
  return {0.0, 0.0, 1.0};
}

}  // namespace nmg::control
