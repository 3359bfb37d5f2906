#include "cli/interrupt.h"

#include <csignal>

namespace dynav::cli {
namespace {

std::atomic<bool> stop_requested{false};
std::atomic<int> received_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler may only touch lock-free atomics");

void OnSignal(int signal) {
  received_signal.store(signal);
  stop_requested.store(true);
}

}  // namespace

const std::atomic<bool>* InstallInterruptHandlers() {
  struct sigaction action = {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the second signal takes the default action
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return &stop_requested;
}

int InterruptExitStatus() {
  const int signal = received_signal.load();
  return signal == 0 ? 0 : 128 + signal;
}

}  // namespace dynav::cli
