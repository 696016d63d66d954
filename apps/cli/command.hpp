#pragma once
// A sub-command of the `abut` program. Each lives in its own file in apps/cli/
// and is listed once in commands.cpp. A command gets its arguments (without the
// program and command names) and the output streams, and returns the exit code:
// 0 success, 1 a numerical failure reported, 2 bad input.
#include <iosfwd>
#include <string>
#include <vector>

namespace abut::cli {

using Args = std::vector<std::string>;

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Args& args, std::ostream& out, std::ostream& err);
};

// All commands, in the order `abut --help` lists them.
const std::vector<Command>& commands();

// Runs `abut ARGS...` in-process (used by main and by the tests).
int RunMain(const Args& args, std::ostream& out, std::ostream& err);

}  // namespace abut::cli
