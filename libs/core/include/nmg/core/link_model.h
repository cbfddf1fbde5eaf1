#pragma once
// Per directed link: latency, jitter, loss and outage windows, all in
// simulated time and drawn from counter-based generators keyed by
// (seed, stream, sender, receiver, send tick). The receiver applies the model:
// DDS delivers every sample reliably, and the receiver decides, the same way
// in every run, whether and at which tick it "arrives".
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "nmg/core/process_id.h"
#include "nmg/core/sim_time.h"

namespace nmg {

// What kind of sample travels: each stream has its own draws.
enum class Stream : std::uint8_t { Consensus = 1, Sync = 2 };

struct OutageWindow {
  SimTimeNs start_ns = 0;  // inclusive
  SimTimeNs end_ns = 0;    // exclusive
  bool contains(SimTimeNs t) const { return t >= start_ns && t < end_ns; }
};

// A temporary change of a link (a scheduled fault): for samples sent inside
// the window, the latency and loss given here replace the link's own, and
// extra_latency_ns is added on top (an agent whose outputs are delayed).
struct LinkChange {
  OutageWindow window;
  std::optional<std::int64_t> latency_ns;
  std::optional<double> loss_probability;
  std::int64_t extra_latency_ns = 0;
};

struct LinkParams {
  std::int64_t latency_ns = 0;   // fixed part of the delay
  std::int64_t jitter_ns = 0;    // extra delay, uniform in [0, jitter_ns]
  double loss_probability = 0.0; // independent per sample
  std::vector<OutageWindow> outages;  // nothing sent or arriving inside gets through
  std::vector<LinkChange> changes;    // applied in order to samples sent inside each window
};

struct Delivery {
  bool delivered = false;
  Tick due_tick = 0;  // first tick at which the receiver may use the sample
};

class LinkModel {
 public:
  LinkModel(std::uint64_t seed, ControlClock clock, LinkParams defaults);

  void set_link(ProcessId from, ProcessId to, LinkParams params);
  const LinkParams& params(ProcessId from, ProcessId to) const;
  // Latency and loss of the link for a sample sent at `sent_at` (changes applied).
  LinkParams effective(ProcessId from, ProcessId to, SimTimeNs sent_at) const;

  // Due tick = send tick + max(1, ceil(delay / control period)): a sample is
  // never usable in the tick it was sent in, so two neighbours never wait for
  // each other's sample of the same tick.
  Delivery decide(Stream stream, ProcessId from, ProcessId to, Tick send_tick) const;

  const ControlClock& clock() const { return clock_; }

 private:
  std::uint64_t seed_;
  ControlClock clock_;
  LinkParams defaults_;
  std::map<std::pair<ProcessId, ProcessId>, LinkParams> links_;
};

}  // namespace nmg
