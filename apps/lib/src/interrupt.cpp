#include "vfbeam/cli/interrupt.hpp"

#include <signal.h>

#include <atomic>

namespace vfbeam::cli {
namespace {

std::atomic<bool> requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_interrupt(int) { requested.store(true); }

}  // namespace

void catch_interrupts() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // the second Ctrl-C takes the default action: the process ends
  sigaction(SIGINT, &sa, nullptr);
}

bool interrupt_requested() { return requested.load(); }

}  // namespace vfbeam::cli
