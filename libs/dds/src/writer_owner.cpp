#include "nmg/dds/writer_owner.h"

#include <algorithm>
#include <cstdio>
#include <random>

namespace nmg::dds {

namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::string hex_of(const std::uint8_t* bytes, std::size_t n) {
  std::string s(2 * n, '0');
  static const char* digits = "0123456789abcdef";
  for (std::size_t i = 0; i < n; ++i) {
    s[2 * i] = digits[bytes[i] >> 4];
    s[2 * i + 1] = digits[bytes[i] & 0xf];
  }
  return s;
}

int digit_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

}  // namespace

std::optional<RunToken> parse_run_token(const std::string& hex) {
  RunToken t{};
  if (hex.size() != 2 * t.size()) return std::nullopt;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const int hi = digit_value(hex[2 * i]), lo = digit_value(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    t[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return t;
}

std::string to_hex(const RunToken& token) { return hex_of(token.data(), token.size()); }

RunToken random_run_token() {
  std::random_device rd;
  RunToken t{};
  for (auto& b : t) b = static_cast<std::uint8_t>(rd());
  return t;
}

rtps::GuidPrefix_t run_prefix(const RunToken& token, ProcessId who, int participant_id) {
  rtps::GuidPrefix_t p;
  p.value[0] = rtps::c_VendorId_eProsima[0];
  p.value[1] = rtps::c_VendorId_eProsima[1];
  p.value[2] = token[0];
  p.value[3] = token[1];
  p.value[4] = static_cast<rtps::octet>(who.role);
  p.value[5] = static_cast<rtps::octet>(who.id & 0xff);
  p.value[6] = static_cast<rtps::octet>(who.id >> 8);
  p.value[7] = static_cast<rtps::octet>(participant_id & 0xff);
  std::copy(token.begin() + 2, token.end(), p.value + 8);
  return p;
}

std::string guid_hex(const rtps::GUID_t& g) {
  return hex_of(g.guidPrefix.value, rtps::GuidPrefix_t::size) + hex_of(g.entityId.value, rtps::EntityId_t::size);
}

std::string vendor_hex(const rtps::GUID_t& g) { return hex_of(g.guidPrefix.value, 2); }

void OwnerCheck::refuse(const rtps::GUID_t& writer) {
  if (std::find(foreign_.begin(), foreign_.end(), writer) != foreign_.end()) return;
  foreign_.push_back(writer);
  if (sink_) sink_(topic_ + " writer " + guid_hex(writer) + " vendor " + vendor_hex(writer));
}

}  // namespace nmg::dds
