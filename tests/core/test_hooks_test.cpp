#include <gtest/gtest.h>

#include "nmg/core/test_hooks.h"

namespace nmg {
namespace {

TEST(TestHooks, ParsesEachHookForItsProcessAndTickOnly) {
  const TestHooks h = TestHooks::parse("hang:agent3@200,lose_consensus:agent2@91");
  ASSERT_EQ(h.hooks().size(), 2u);
  EXPECT_TRUE(h.has(TestHooks::Kind::Hang, {Role::Agent, 3}, 200));
  EXPECT_FALSE(h.has(TestHooks::Kind::Hang, {Role::Agent, 3}, 199));
  EXPECT_FALSE(h.has(TestHooks::Kind::Hang, {Role::Relay, 3}, 200));
  EXPECT_FALSE(h.has(TestHooks::Kind::LoseConsensus, {Role::Agent, 3}, 200));
  EXPECT_TRUE(h.has(TestHooks::Kind::LoseConsensus, {Role::Agent, 2}, 91));
}

TEST(TestHooks, NothingSetMeansNoHooks) { EXPECT_TRUE(TestHooks::parse("").hooks().empty()); }

TEST(TestHooks, AnEntryNotUnderstoodIsAnErrorNamingIt) {
  for (const char* bad : {"hang", "hang:agent3", "hang:@3", "hang:agent3@", "hang:agent3@x", "freeze:agent3@1"}) {
    try {
      (void)TestHooks::parse(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace nmg
