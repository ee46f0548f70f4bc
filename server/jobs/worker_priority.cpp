#include "server/jobs/worker_priority.h"

#include <algorithm>
#include <cerrno>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace mirsplan::server {

void lower_worker_priority() {
  thread_local bool lowered = false;
  if (lowered) return;
  lowered = true;
  const auto thread = static_cast<id_t>(::syscall(SYS_gettid));
  errno = 0;
  const int current = ::getpriority(PRIO_PROCESS, thread);
  if (errno != 0) return;
  (void)::setpriority(PRIO_PROCESS, thread, std::min(19, current + kWorkerNiceness));
}

}  // namespace mirsplan::server
