// Only the registered writer counts (docs/protocol.md, "Who may write").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "nmg/dds/writer_owner.h"

namespace nmg::dds {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

const RunToken kToken{0x12, 0x34, 0x56, 0x78, 0x9a, 0xbc};

rtps::GUID_t writer_of(const rtps::GuidPrefix_t& prefix, std::uint8_t key = 3) {
  rtps::GUID_t g;
  g.guidPrefix = prefix;
  g.entityId.value[2] = key;
  g.entityId.value[3] = 0x03;  // user writer, no key
  return g;
}

TEST(RunToken, RoundTripsThroughHexAndRefusesAnythingElse) {
  EXPECT_EQ(to_hex(kToken), "123456789abc");
  EXPECT_EQ(parse_run_token("123456789abc"), kToken);
  EXPECT_FALSE(parse_run_token("123456789ab"));
  EXPECT_FALSE(parse_run_token("123456789abG"));
  EXPECT_FALSE(parse_run_token("123456789ABC"));
}

TEST(RunPrefix, CarriesVendorTokenAndProcessAndDiffersBetweenProcessesInItsFirstEightBytes) {
  const auto p = run_prefix(kToken, {Role::Agent, 3}, 5);
  const std::vector<int> expected{0x01, 0x0f, 0x12, 0x34, 2, 3, 0, 5, 0x56, 0x78, 0x9a, 0xbc};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(p.value[i], expected[i]) << i;
  // Fast DDS takes equal bytes 0-7 for "the same process": never so for two processes of a run.
  const auto q = run_prefix(kToken, {Role::Agent, 4}, 6);
  EXPECT_FALSE(writer_of(p).is_on_same_process_as(writer_of(q)));
  EXPECT_TRUE(writer_of(p).is_on_same_host_as(writer_of(q)));
}

TEST(OwnerCheck, AcceptsTheOwnerInAnyParticipantSlotAndRefusesEveryOtherWriterReportingEachOnce) {
  std::vector<std::string> reports;
  OwnerCheck check(run_prefix(kToken, {Role::Agent, 3}, 0), "nmg/command/3",
                   [&](const std::string& d) { reports.push_back(d); });
  EXPECT_TRUE(check.accepts(writer_of(run_prefix(kToken, {Role::Agent, 3}, 4))));   // the agent as started
  EXPECT_TRUE(check.accepts(writer_of(run_prefix(kToken, {Role::Agent, 3}, 23))));  // its replacement
  EXPECT_TRUE(reports.empty());

  // Another agent of the run, the same agent of another run, a relay with the same id.
  EXPECT_FALSE(check.accepts(writer_of(run_prefix(kToken, {Role::Agent, 4}, 5))));
  RunToken other = kToken;
  other[5] ^= 1;
  EXPECT_FALSE(check.accepts(writer_of(run_prefix(other, {Role::Agent, 3}, 4))));
  EXPECT_FALSE(check.accepts(writer_of(run_prefix(kToken, {Role::Relay, 3}, 4))));
  // A writer with Fast DDS's own prefix (vendor, host, pid, random, participant), as measured.
  rtps::GuidPrefix_t stray;
  const std::vector<int> bytes{0x01, 0x0f, 0x78, 0xfd, 0xb8, 0x74, 0xaa, 0x49, 0, 0, 0, 0};
  for (std::size_t i = 0; i < bytes.size(); ++i) stray.value[i] = static_cast<rtps::octet>(bytes[i]);
  EXPECT_FALSE(check.accepts(writer_of(stray)));
  EXPECT_FALSE(check.accepts(writer_of(stray)));  // reported once per writer
  ASSERT_EQ(reports.size(), 4u);
  EXPECT_EQ(check.foreign_writers(), 4u);
  EXPECT_EQ(reports[3], "nmg/command/3 writer 010f78fdb874aa490000000000000303 vendor 010f");
}

TEST(OwnerCheck, WithoutARunTokenEveryWriterCounts) {
  OwnerCheck open;
  EXPECT_FALSE(open.enabled());
  EXPECT_TRUE(open.accepts(writer_of(run_prefix(kToken, {Role::Agent, 4}, 5))));
}

}  // namespace
}  // namespace nmg::dds
