#pragma once
// CliTest: a GoogleTest fixture for tests that drive the `abut` commands in-process
// (RunMain of apps/cli/command.hpp): a fresh temporary folder per test, root_
// (tests/support/temp_folder.hpp), and Run() returning the exit code and both streams.
#include <gtest/gtest.h>
#include <filesystem>
#include <sstream>
#include <string>

#include "apps/cli/command.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut::cli::testing {

class CliTest : public ::testing::Test {
 protected:
  // `prefix` names the test's folders under the system's temporary directory.
  explicit CliTest(const std::string& prefix) : folder_(prefix) {}

  struct Outcome {
    int code;
    std::string out, err;
  };
  static Outcome Run(const Args& args) {
    std::ostringstream out, err;
    const int code = RunMain(args, out, err);
    return {code, out.str(), err.str()};
  }

 private:
  abut::testing::TempFolder folder_;

 protected:
  const std::filesystem::path root_ = folder_.path();
};

}  // namespace abut::cli::testing
