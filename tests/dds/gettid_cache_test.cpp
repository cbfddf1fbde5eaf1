// The node executables' syscall() (libs/dds/src/gettid_cache.cpp) must be
// indistinguishable from the C library's: checked against gettid(), which
// does not go through syscall(), and against the plain calls.
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <set>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace {

TEST(GettidCache, EveryThreadGetsItsOwnIdAgainAndAgain) {
  EXPECT_EQ(syscall(SYS_gettid), gettid());
  EXPECT_EQ(syscall(SYS_gettid), gettid());  // from the cache now
  std::vector<long> ids(4, -1), real(4, -2);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    threads.emplace_back([&, i] {
      real[i] = gettid();
      syscall(SYS_gettid);
      ids[i] = syscall(SYS_gettid);
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(ids, real);
  EXPECT_EQ(std::set<long>(ids.begin(), ids.end()).size(), ids.size());
}

TEST(GettidCache, AForkedChildGetsItsNewId) {
  const long parent = syscall(SYS_gettid);  // cached in the parent
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(syscall(SYS_gettid) == gettid() && syscall(SYS_gettid) != parent ? 0 : 1);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(GettidCache, OtherCallsPassThroughWithTheirArguments) {
  EXPECT_EQ(syscall(SYS_getpid), getpid());
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const char text[] = "nmg";
  EXPECT_EQ(syscall(SYS_write, fds[1], text, 3), 3);
  char got[4] = {};
  EXPECT_EQ(syscall(SYS_read, fds[0], got, 3), 3);
  EXPECT_STREQ(got, "nmg");
  EXPECT_EQ(syscall(SYS_close, fds[0]), 0);
  EXPECT_EQ(syscall(SYS_close, fds[1]), 0);
  EXPECT_EQ(syscall(SYS_close, fds[1]), -1);  // errno-style failure, as from the C library
}

}  // namespace
