#pragma once
// Cooperative interruption (SIGINT, SIGTERM). The program's signal handler only
// records the signal (RequestInterrupt: one lock-free atomic store, safe in a
// handler); long computations check it at their boundaries (the transient
// analysis before every step, the output commit before it swaps the folder) and
// throw Interrupted, which unwinds normally: staging files are removed, nothing
// is written half-way, and the program exits with 128 + the signal (130, 143).
#include <atomic>
#include <string>

#include "lib/core/errors.hpp"

namespace abut {

class Interrupted : public Error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Async-signal-safe: stores the signal number (the first one wins).
void RequestInterrupt(int signal) noexcept;
// The recorded signal, 0 if none.
[[nodiscard]] int interruptSignal() noexcept;
// Forgets the request (tests; a program that handled it and goes on).
void ClearInterrupt() noexcept;
// Throws Interrupted if a signal was recorded.
void ThrowIfInterrupted();

// "SIGINT", "SIGTERM", else "signal N".
[[nodiscard]] std::string signalName(int signal);

}  // namespace abut
