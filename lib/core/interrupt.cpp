#include "lib/core/interrupt.hpp"

#include <csignal>

namespace abut {

namespace {

// A plain int would be a data race between the handler and the loop; a lock-free
// atomic is what a signal handler may touch.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

}  // namespace

Interrupted::Interrupted(int signal)
    : Error(fmt::format("interrupted by {}: the analysis stopped at a step boundary, nothing was written",
                        signalName(signal))),
      signal_(signal) {}

void RequestInterrupt(int signal) noexcept {
  int none = 0;
  g_signal.compare_exchange_strong(none, signal, std::memory_order_relaxed);
}

int interruptSignal() noexcept { return g_signal.load(std::memory_order_relaxed); }

void ClearInterrupt() noexcept { g_signal.store(0, std::memory_order_relaxed); }

void ThrowIfInterrupted() {
  if (const int s = interruptSignal()) throw Interrupted(s);
}

std::string signalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return fmt::format("signal {}", signal);
}

}  // namespace abut
