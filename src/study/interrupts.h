// SIGINT, SIGTERM and SIGHUP stop a run cleanly: the handler only records the signal; the protocol
// polls it after every step, ends the run, and the command writes what was measured.
#pragma once

#include <atomic>

namespace shearbox::study {

// Installs the handlers (once) and returns the flag they set: 0, or the signal's number.
const std::atomic<int>& install_interrupt_handlers();

// 128 + signal, the shell's convention (130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP).
inline int interrupted_exit_code(int signal_number) { return 128 + signal_number; }

}  // namespace shearbox::study
