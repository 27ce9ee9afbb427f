#include "manobra/support/process.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <vector>

namespace manobra::support {
namespace {

TEST(Process, NamesSignals) {
  EXPECT_EQ(signal_name(SIGSEGV), "SIGSEGV");
  EXPECT_EQ(signal_name(SIGKILL), "SIGKILL");
  EXPECT_EQ(signal_name(200), "signal 200");
}

TEST(Process, ReapsAChildAndRefusesAStranger) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) ::_exit(3);
  const int status = reap(pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_EQ(reap(pid), -1);  // already reaped
}

TEST(Process, AddressSpaceLimitHoldsInTheChild) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "sanitizer runtimes reserve more address space than any small limit";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
  GTEST_SKIP() << "sanitizer runtimes reserve more address space than any small limit";
#endif
#endif
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (!set_address_space_limit(std::uint64_t{512} << 20)) ::_exit(10);
    void* big = std::malloc(std::size_t{1} << 30);  // 1 GiB: more than the limit
    ::_exit(big == nullptr ? 0 : 11);
  }
  const int status = reap(pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(set_address_space_limit(0));  // 0 leaves the limit as it is
}

}  // namespace
}  // namespace manobra::support
