// Plan workers run at a lower CPU priority than the threads that answer requests.
#include <algorithm>
#include <thread>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "server/jobs/worker_priority.h"

namespace mirsplan::server {
namespace {

TEST(WorkerPriority, LowersOnlyTheCallingThreadOnce) {
  const auto nice_of = [] {
    return getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)));
  };
  const int main_before = nice_of();
  int first = 0, second = 0, before = 0;
  std::thread worker([&] {
    before = nice_of();
    lower_worker_priority();
    first = nice_of();
    lower_worker_priority();  // once per thread
    second = nice_of();
  });
  worker.join();
  EXPECT_EQ(first, std::min(19, before + kWorkerNiceness));
  EXPECT_EQ(second, first);
  EXPECT_EQ(nice_of(), main_before);  // the other threads keep theirs
}

}  // namespace
}  // namespace mirsplan::server
