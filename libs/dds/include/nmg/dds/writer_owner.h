#pragma once
// Who may write a per-sender topic (docs/protocol.md, "Who may write").
//
// The launcher draws a random run token (6 bytes) per run and hands it to
// every node; each node's participant takes a GUID prefix built from it and
// from the process's identity, so every process knows the exact prefix of
// each topic's owner before anything is discovered. A reader with an
// OwnerCheck takes samples only from a writer with that prefix; any other
// writer's samples are dropped and the writer is reported once.
//
// Prefix layout (12 bytes): 0-1 vendor id (eProsima 01 0f), 2-3 token bytes
// 0-1, 4 role, 5-6 process id (little endian), 7 participant id (a
// replacement takes a new one), 8-11 token bytes 2-5. Bytes 0-3 are equal for
// the whole run (Fast DDS's "same host" test) and bytes 0-7 differ between
// processes (its "same process" test).
//
// This guards against a writer that does not know the run (a stray program,
// another run, another vendor's tool); it is no authentication: a writer that
// copies an owner's prefix from discovery traffic is not caught (that needs
// DDS-Security).
#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/rtps/common/Guid.h>

#include "nmg/core/process_id.h"

namespace nmg::dds {

using RunToken = std::array<std::uint8_t, 6>;

// 12 lower-case hex digits; nullopt if `hex` is not that.
std::optional<RunToken> parse_run_token(const std::string& hex);
std::string to_hex(const RunToken& token);
// A fresh random token (std::random_device).
RunToken random_run_token();

eprosima::fastrtps::rtps::GuidPrefix_t run_prefix(const RunToken& token, ProcessId who, int participant_id);
// The 16 bytes of a GUID as 32 hex digits; the vendor id as 4.
std::string guid_hex(const eprosima::fastrtps::rtps::GUID_t& g);
std::string vendor_hex(const eprosima::fastrtps::rtps::GUID_t& g);

// Told once per foreign writer of a topic: the event detail.
using ForeignWriterSink = std::function<void(const std::string& detail)>;

class OwnerCheck {
 public:
  // Accepts every writer (no run token: a node started by hand).
  OwnerCheck() = default;
  OwnerCheck(const eprosima::fastrtps::rtps::GuidPrefix_t& owner, std::string topic, ForeignWriterSink sink)
      : enabled_(true), owner_(owner), topic_(std::move(topic)), sink_(std::move(sink)) {}

  bool enabled() const { return enabled_; }
  // Per sample: two compares against the owner's prefix (byte 7, the
  // participant id, is free); the slow path only for a foreign writer.
  bool accepts(const eprosima::fastrtps::rtps::GUID_t& writer) {
    if (!enabled_) return true;
    const auto* p = writer.guidPrefix.value;
    const auto* o = owner_.value;
    if (std::memcmp(p, o, 7) == 0 && std::memcmp(p + 8, o + 8, 4) == 0) return true;
    refuse(writer);
    return false;
  }
  // Foreign writers seen so far.
  std::size_t foreign_writers() const { return foreign_.size(); }

 private:
  void refuse(const eprosima::fastrtps::rtps::GUID_t& writer);

  bool enabled_ = false;
  eprosima::fastrtps::rtps::GuidPrefix_t owner_;
  std::string topic_;
  ForeignWriterSink sink_;
  std::vector<eprosima::fastrtps::rtps::GUID_t> foreign_;
};

}  // namespace nmg::dds
