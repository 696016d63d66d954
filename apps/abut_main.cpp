// abut: the command line program. See `abut --help` and README.md.
#include <csignal>
#include <iostream>

#include "apps/cli/command.hpp"
#include "lib/core/interrupt.hpp"

namespace {

// Only records the signal (lib/core/interrupt.hpp); the analysis stops at its next
// step boundary and unwinds. SA_RESETHAND: a second Ctrl-C kills at once.
extern "C" void OnSignal(int signal) { abut::RequestInterrupt(signal); }

void InstallSignalHandlers() {
  struct sigaction action = {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  for (int s : {SIGINT, SIGTERM}) sigaction(s, &action, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  InstallSignalHandlers();
  const int code = abut::cli::RunMain(abut::cli::Args(argv + 1, argv + argc), std::cout, std::cerr);
  // A signal after the output was committed: the files are complete, but the
  // caller asked to stop, so say so and exit as interrupted.
  if (const int s = abut::interruptSignal(); s != 0 && code == 0) {
    std::cerr << "abut: interrupted by " << abut::signalName(s) << " after the output was written\n";
    return 128 + s;
  }
  return code;
}
