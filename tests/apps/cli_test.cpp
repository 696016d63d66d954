#include <gtest/gtest.h>

#include <sstream>

#include "apps/cli/command.hpp"

namespace abut::cli {
namespace cli_test {

TEST(Cli, UnknownCommandIsBadInput) {
  std::ostringstream out, err;
  EXPECT_EQ(RunMain({"frobnicate"}, out, err), 2);
  EXPECT_NE(err.str().find("unknown command 'frobnicate'"), std::string::npos);
}

TEST(Cli, BadLogLevelNamesTheOption) {
  std::ostringstream out, err;
  EXPECT_EQ(RunMain({"--log-level", "loud", "demo"}, out, err), 2);
  EXPECT_NE(err.str().find("--log-level"), std::string::npos);
}

TEST(Cli, HelpListsCommands) {
  std::ostringstream out, err;
  EXPECT_EQ(RunMain({"--help"}, out, err), 0);
  for (const auto& c : commands()) EXPECT_NE(out.str().find(c.name), std::string::npos);
}

}  // namespace cli_test
}  // namespace abut::cli
