// Ctrl-C cancels the run in progress; the command still writes its
// best-so-far result and exits 130.
#pragma once

#include <mirsplan/cancellation.h>

namespace mirsplan::cli {

// While it lives, SIGINT cancels `token`; then SIGINT is the default again.
class InterruptCancels {
 public:
  explicit InterruptCancels(CancellationToken& token);
  ~InterruptCancels();
  InterruptCancels(const InterruptCancels&) = delete;
  InterruptCancels& operator=(const InterruptCancels&) = delete;
};

}  // namespace mirsplan::cli
