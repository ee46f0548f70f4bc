#include "clients/cli/interrupt.h"

#include <csignal>

namespace mirsplan::cli {

namespace {
CancellationToken* g_interrupt = nullptr;
}  // namespace

extern "C" void mirsplan_cli_on_interrupt(int) {
  if (g_interrupt) g_interrupt->cancel();
}

InterruptCancels::InterruptCancels(CancellationToken& token) {
  g_interrupt = &token;
  std::signal(SIGINT, mirsplan_cli_on_interrupt);
}

InterruptCancels::~InterruptCancels() {
  std::signal(SIGINT, SIG_DFL);
  g_interrupt = nullptr;
}

}  // namespace mirsplan::cli
