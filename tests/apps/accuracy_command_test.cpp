// `abut accuracy`: JSON keys and values against the closed form of average
// acceleration, the default table, and bad input (exit code 2 naming the option).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "apps/cli/command.hpp"

namespace abut::cli {
namespace accuracy_command_test {

TEST(AccuracyCommand, JsonForOneRatioMatchesTheNewmarkClosedForm) {
  std::ostringstream out, err;
  ASSERT_EQ(RunMain({"accuracy", "--integrator", "newmark", "--dt-over-T", "0.1", "--json"}, out, err), 0)
      << err.str();
  const auto j = nlohmann::json::parse(out.str());
  ASSERT_TRUE(j.is_object()) << out.str();
  EXPECT_EQ(j.at("integrator"), "newmark");
  EXPECT_EQ(j.at("dt_over_T").get<double>(), 0.1);
  // T_num/T = (pi dt/T) / atan(pi dt/T) for average acceleration.
  const double x = std::numbers::pi * 0.1;
  EXPECT_NEAR(j.at("period_elongation").get<double>(), x / std::atan(x) - 1.0, 1e-9);
  EXPECT_NEAR(j.at("amplitude_decay").get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(j.at("spectral_radius").get<double>(), 1.0, 1e-12);
}

TEST(AccuracyCommand, SeveralRatiosGiveAnArrayAndRhoInfIsUsed) {
  std::ostringstream out, err;
  ASSERT_EQ(RunMain({"accuracy", "--integrator", "generalized-alpha", "--rho-inf", "0.5", "--dt-over-T", "0.1,10",
                     "--dt-over-T", "10000", "--json"},
                    out, err),
            0)
      << err.str();
  const auto j = nlohmann::json::parse(out.str());
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[2].at("dt_over_T").get<double>(), 10000.0);
  // rho -> rho_inf = 0.5 as dt/T -> infinity (within 1e-3 at 1e4, accuracy_test.cpp).
  EXPECT_NEAR(j[2].at("spectral_radius").get<double>(), 0.5, 1e-3);
}

TEST(AccuracyCommand, DefaultTableListsTheFiveRatios) {
  std::ostringstream out, err;
  ASSERT_EQ(RunMain({"accuracy", "--integrator", "houbolt"}, out, err), 0) << err.str();
  for (const char* r : {"0.01", "0.05", "0.1", "0.2", "0.5"}) EXPECT_NE(out.str().find(r), std::string::npos) << r;
  EXPECT_NE(out.str().find("period elongation"), std::string::npos);
  // Houbolt at dt/T = 0.1: PE 0.1232057, AD 0.2921332 (its characteristic polynomial).
  EXPECT_NE(out.str().find("1.232057e-01"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("2.921332e-01"), std::string::npos) << out.str();
}

TEST(AccuracyCommand, UnstableRatioPrintsInfAndJsonNull) {
  std::ostringstream out, err;
  ASSERT_EQ(RunMain({"accuracy", "--integrator", "newmark-linear", "--dt-over-T", "1", "--json"}, out, err), 0);
  const auto j = nlohmann::json::parse(out.str());
  EXPECT_TRUE(j.at("period_elongation").is_null());
  EXPECT_GT(j.at("spectral_radius").get<double>(), 1.0);
}

TEST(AccuracyCommand, BadInputIsExitCodeTwoNamingTheOption) {
  struct Case {
    Args args;
    const char* fragment;
  };
  const std::vector<Case> cases = {
      {{"accuracy", "--integrator", "euler"}, "euler"},
      {{"accuracy", "--dt-over-T", "0.1"}, "--integrator"},
      {{"accuracy", "--integrator", "houbolt", "--dt-over-T", "-1"}, "--dt-over-T"},
      {{"accuracy", "--integrator", "houbolt", "--dt-over-T", "abc"}, "--dt-over-T"},
      {{"accuracy", "--integrator", "houbolt", "--rho-inf", "0.5"}, "--rho-inf"},
      {{"accuracy", "--integrator", "generalized-alpha", "--rho-inf", "2"}, "--rho-inf"},
      {{"accuracy", "--integrator"}, "--integrator"},
      {{"accuracy", "--integrator", "houbolt", "--frobnicate"}, "--frobnicate"},
  };
  for (const auto& c : cases) {
    std::ostringstream out, err;
    EXPECT_EQ(RunMain(c.args, out, err), 2) << c.fragment;
    EXPECT_NE(err.str().find(c.fragment), std::string::npos) << err.str();
  }
}

}  // namespace accuracy_command_test
}  // namespace abut::cli

namespace abut::cli {
namespace accuracy_command_test {

// Per mode of a scene: every structure's modes, dt / T_i, in the JSON array.
TEST(AccuracyCommandScene, EveryModeOfTheLioliosScene) {
  std::ostringstream out, err;
  const std::string scene = std::string(ABUT_SOURCE_DIR) + "/scenes/liolios-two-buildings.json";
  ASSERT_EQ(RunMain({"accuracy", "--integrator", "houbolt", "--scene", scene, "--dt", "0.002", "--json"}, out, err), 0)
      << err.str();
  const auto j = nlohmann::json::parse(out.str());
  ASSERT_EQ(j.size(), 6u);  // 3 modes of A, 3 of B
  for (const auto& m : j) {
    EXPECT_NEAR(m["dt_over_T"].get<double>(), 0.002 / m["period"].get<double>(), 1e-12);
    EXPECT_GT(m["period_elongation"].get<double>(), 0.0);  // Houbolt lengthens every period
  }
  EXPECT_EQ(j[0]["structure"], "A");
  EXPECT_NEAR(j[0]["period"].get<double>(), 0.541112839, 1e-6);  // A's first period with P-Delta
  std::ostringstream out2, err2;
  EXPECT_EQ(RunMain({"accuracy", "--integrator", "houbolt", "--dt", "0.01"}, out2, err2), 2);
}

}  // namespace accuracy_command_test
}  // namespace abut::cli
