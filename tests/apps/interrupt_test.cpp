// SIGINT / SIGTERM on the `abut` executable (apps/abut_main.cpp, lib/core/interrupt.hpp):
// the run stops at a step boundary, the output folder keeps its earlier set whole,
// no staging folder is left, and the exit code is 128 + the signal (143, 130).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "tests/support/cli_test.hpp"

namespace interrupt_test {

namespace fs = std::filesystem;
const std::string kOscillators = std::string(ABUT_SOURCE_DIR) + "/scenes/two-oscillators.json";

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// True once the process has a handler for `signal` (SigCgt in /proc/PID/status):
// from then on the signal is the program's to handle, not a default kill.
bool Catches(pid_t pid, int signal) {
  std::ifstream status(fmt::format("/proc/{}/status", pid));
  for (std::string line; std::getline(status, line);)
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (signal - 1)) & 1u;
  return false;
}

// Starts abut with `args` (stdout, stderr to `log`), sends `signal` once it catches
// it, and returns the exit status.
int RunAndSignal(const std::vector<std::string>& args, int signal, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv = {const_cast<char*>(ABUT_EXE)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(ABUT_EXE, argv.data());
    ::_exit(127);
  }
  for (int i = 0; i < 20000 && !Catches(pid, signal); ++i) std::this_thread::sleep_for(std::chrono::microseconds(100));
  ::kill(pid, signal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
}

class Interrupt : public abut::cli::testing::CliTest {
 protected:
  Interrupt() : CliTest("abut-interrupt-test") {}
  // An earlier output set in `dir` (as AtomicOutput writes it, with its manifest).
  static void EarlierSet(const fs::path& dir) {
    fs::create_directories(dir);
    std::ofstream(dir / "summary.json") << "old summary";
    std::ofstream(dir / "history.csv") << "old history";
    std::ofstream(dir / ".abut-output") << "summary.json\nhistory.csv\n";
  }
  void ExpectEarlierSetAlone(const fs::path& dir) {
    EXPECT_EQ(Read(dir / "summary.json"), "old summary");
    EXPECT_EQ(Read(dir / "history.csv"), "old history");
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(root_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"log.txt", dir.filename().string()}));  // no staging left
  }
};

// A run of 1000 s (two million steps): it is inside the time-stepping loop, far
// from its end, whenever the signal comes.
TEST_F(Interrupt, SigtermStopsTheRunExit143AndKeepsTheEarlierSet) {
  const fs::path out = root_ / "out";
  EarlierSet(out);
  const int code = RunAndSignal({"run", kOscillators, "--out", out.string(), "--duration", "1000", "--no-progress"},
                                SIGTERM, root_ / "log.txt");
  EXPECT_EQ(code, 143) << Read(root_ / "log.txt");
  EXPECT_NE(Read(root_ / "log.txt").find("interrupted by SIGTERM"), std::string::npos) << Read(root_ / "log.txt");
  ExpectEarlierSetAlone(out);
}

TEST_F(Interrupt, SigintStopsASweepExit130) {
  const fs::path out = root_ / "sweep";
  EarlierSet(out);
  const int code = RunAndSignal({"sweep", kOscillators, "--gap", "0:0.01:0.005", "--out", out.string(), "--dt",
                                 "0.00001"},
                                SIGINT, root_ / "log.txt");
  EXPECT_EQ(code, 130) << Read(root_ / "log.txt");
  ExpectEarlierSetAlone(out);
}

}  // namespace interrupt_test
