#include "nmg/core/link_model.h"

#include <algorithm>
#include <stdexcept>

#include "nmg/core/counter_rng.h"

namespace nmg {

namespace {

std::uint64_t key_of(ProcessId p) {
  return (static_cast<std::uint64_t>(p.role) << 16) | p.id;
}

bool in_any_outage(const std::vector<OutageWindow>& outages, SimTimeNs t) {
  return std::any_of(outages.begin(), outages.end(), [t](const OutageWindow& w) { return w.contains(t); });
}

bool valid_loss(double p) { return p >= 0.0 && p <= 1.0; }

void check(const LinkParams& p) {
  if (p.latency_ns < 0 || p.jitter_ns < 0) throw std::invalid_argument("link latency and jitter must be >= 0");
  if (!valid_loss(p.loss_probability)) throw std::invalid_argument("link loss probability must be in [0, 1]");
  for (const LinkChange& c : p.changes) {
    if ((c.latency_ns && *c.latency_ns < 0) || c.extra_latency_ns < 0) {
      throw std::invalid_argument("link change latency must be >= 0");
    }
    if (c.loss_probability && !valid_loss(*c.loss_probability)) {
      throw std::invalid_argument("link change loss probability must be in [0, 1]");
    }
  }
}

}  // namespace

LinkModel::LinkModel(std::uint64_t seed, ControlClock clock, LinkParams defaults)
    : seed_(seed), clock_(clock), defaults_(std::move(defaults)) {
  check(defaults_);
}

void LinkModel::set_link(ProcessId from, ProcessId to, LinkParams params) {
  check(params);
  links_[{from, to}] = std::move(params);
}

const LinkParams& LinkModel::params(ProcessId from, ProcessId to) const {
  auto it = links_.find({from, to});
  return it == links_.end() ? defaults_ : it->second;
}

LinkParams LinkModel::effective(ProcessId from, ProcessId to, SimTimeNs sent_at) const {
  LinkParams p = params(from, to);
  for (const LinkChange& c : p.changes) {
    if (!c.window.contains(sent_at)) continue;
    if (c.latency_ns) p.latency_ns = *c.latency_ns;
    if (c.loss_probability) p.loss_probability = *c.loss_probability;
    p.latency_ns += c.extra_latency_ns;
  }
  return p;
}

Delivery LinkModel::decide(Stream stream, ProcessId from, ProcessId to, Tick send_tick) const {
  const LinkParams& base_params = params(from, to);
  // The common case (no change in force) copies nothing.
  const bool changed = std::any_of(base_params.changes.begin(), base_params.changes.end(),
                                   [&](const LinkChange& c) { return c.window.contains(clock_.time_of(send_tick)); });
  const LinkParams changed_params = changed ? effective(from, to, clock_.time_of(send_tick)) : LinkParams{};
  const LinkParams& p = changed ? changed_params : base_params;
  const std::uint64_t base =
      hash_keys(seed_, {static_cast<std::uint64_t>(stream), key_of(from), key_of(to),
                        static_cast<std::uint64_t>(send_tick)});
  const bool lost = unit_interval(splitmix64(base ^ 1)) < p.loss_probability;
  const std::int64_t jitter = p.jitter_ns > 0
      ? static_cast<std::int64_t>(splitmix64(base ^ 2) % static_cast<std::uint64_t>(p.jitter_ns + 1))
      : 0;
  const std::int64_t delay_ns = p.latency_ns + jitter;
  const Tick due = send_tick + std::max<Tick>(1, ceil_div(delay_ns, clock_.period_ns));
  const SimTimeNs sent_at = clock_.time_of(send_tick);
  const SimTimeNs arrives_at = sent_at + delay_ns;
  const bool cut = in_any_outage(p.outages, sent_at) || in_any_outage(p.outages, arrives_at);
  return Delivery{!lost && !cut, due};
}

}  // namespace nmg
