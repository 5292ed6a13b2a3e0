#include "study/interrupts.h"

#include <csignal>

namespace shearbox::study {
namespace {

std::atomic<int> g_signal{0};  // lock-free, so the handler may write it
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void record_signal(int signal_number) { g_signal.store(signal_number); }

}  // namespace

const std::atomic<int>& install_interrupt_handlers() {
  std::signal(SIGINT, record_signal);
  std::signal(SIGTERM, record_signal);
  std::signal(SIGHUP, record_signal);  // a closed terminal or a dropped ssh: stop as for SIGTERM
  return g_signal;
}

}  // namespace shearbox::study
