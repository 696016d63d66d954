// The version string (lib/core/version.hpp) studies record: CMake's project version.
#include "lib/core/version.hpp"

#include <gtest/gtest.h>

#include <regex>

TEST(Version, IsTheProjectsMajorMinorPatch) {
  EXPECT_TRUE(std::regex_match(abut::abutVersion(), std::regex(R"(\d+\.\d+\.\d+)"))) << abut::abutVersion();
}
