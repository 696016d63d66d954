#pragma once
// CliTest: a GoogleTest fixture for tests that drive the `abut` commands in-process
// (runMain of apps/cli/command.hpp): a fresh temporary folder per test, removed
// afterwards, and Run() returning the exit code and both streams.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fmt/format.h>
#include <sstream>
#include <string>

#include "apps/cli/command.hpp"

namespace abut::cli::testing {

class CliTest : public ::testing::Test {
 protected:
  // `prefix` names the test's folders under the system's temporary directory.
  explicit CliTest(std::string prefix) : prefix_(std::move(prefix)) {}

  void SetUp() override {
    static int counter = 0;
    root_ = std::filesystem::temp_directory_path() / fmt::format("{}-{}-{}", prefix_, ::getpid(), counter++);
    std::filesystem::create_directories(root_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }

  struct Outcome {
    int code;
    std::string out, err;
  };
  static Outcome Run(const Args& args) {
    std::ostringstream out, err;
    const int code = runMain(args, out, err);
    return {code, out.str(), err.str()};
  }

  std::filesystem::path root_;

 private:
  std::string prefix_;
};

}  // namespace abut::cli::testing
