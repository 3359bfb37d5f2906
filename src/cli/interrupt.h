// Ctrl-C (SIGINT) and SIGTERM as a request to stop after the runs under way,
// so a long batch can save what it finished. A second signal kills at once.
#pragma once

#include <atomic>

namespace dynav::cli {

// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>* InstallInterruptHandlers();

// 128 + the signal received (the shell's convention), or 0 when none came.
int InterruptExitStatus();

}  // namespace dynav::cli
