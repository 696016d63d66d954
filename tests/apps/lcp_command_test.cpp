// `abut lcp`: end to end through RunMain, output parsed as JSON.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli/command.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut::cli {
namespace lcp_command_test {

std::string siconos(const char* file) { return std::string(ABUT_SHARED_DIR) + "/lcp-cases/siconos/" + file; }

struct CliRun {
  int code;
  std::string out, err;
};

CliRun run(const Args& args) {
  std::ostringstream out, err;
  const int code = RunMain(args, out, err);
  return {code, out.str(), err.str()};
}

TEST(LcpCommand, JsonOnASiconosFile) {
  // lcp_ortiz (P, n = 4), with every solver: same v, status solved, exit 0.
  for (const char* solver : {"lemke", "murty", "bpp", "pgs", "enum"}) {
    const CliRun r = run({"lcp", siconos("lcp_ortiz.dat"), "--json", "--solver", solver});
    ASSERT_EQ(r.code, 0) << solver << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "solved");
    EXPECT_EQ(j["solver"], solver);
    EXPECT_EQ(j["n"], 4);
    ASSERT_EQ(j["v"].size(), 4u);
    ASSERT_EQ(j["w"].size(), 4u);
    EXPECT_LE(j["residual"].get<double>(), 1e-9 * 3.0);  // 1e-9 (1 + ||q||_inf), ||q|| = 2
    EXPECT_GE(j["iterations"].get<int>(), 1);
    for (int i = 0; i < 4; ++i) {
      const double v = j["v"][i], w = j["w"][i];
      EXPECT_GE(v, 0.0);
      EXPECT_GE(w, -1e-9 * 3.0);
      EXPECT_LE(std::abs(v * w), 1e-9 * 3.0 * (1 + std::abs(v) + std::abs(w)));
    }
  }
}

TEST(LcpCommand, NotSolvedExitsOne) {
  const CliRun ray = run({"lcp", siconos("lcp_Pang_isolated_sol_perturbed.dat"), "--json"});
  EXPECT_EQ(ray.code, 1);
  EXPECT_EQ(nlohmann::json::parse(ray.out)["status"], "ray termination");
  const CliRun inf = run({"lcp", siconos("lcp_Pang_isolated_sol_perturbed.dat"), "--solver", "enum"});
  EXPECT_EQ(inf.code, 1);
  EXPECT_NE(inf.out.find("status:     infeasible"), std::string::npos) << inf.out;
  const CliRun notp = run({"lcp", siconos("lcp_CPS_2.dat"), "--solver", "pgs"});
  EXPECT_EQ(notp.code, 1);
  EXPECT_NE(notp.out.find("status:     not P"), std::string::npos);
  EXPECT_NE(notp.out.find("P-matrix:   no (principal minors of order 1): minor of {0} = 0"), std::string::npos) << notp.out;
}

TEST(LcpCommand, PlainFormatAndTextOutput) {
  const abut::testing::TempFolder dir("abut-lcp-command-test");
  const std::string path = (dir / "plain.txt").string();
  {
    std::ofstream f(path);
    f << "2\n2 1\n1 2\n-1 -1\n";  // v = (1/3, 1/3)
  }
  const CliRun r = run({"lcp", path});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("status:     solved"), std::string::npos);
  EXPECT_NE(r.out.find("v = [0.3333333333, 0.3333333333]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("P-matrix:   yes"), std::string::npos);
  // Forcing the Siconos reader on it fails with the file and field named.
  const CliRun bad = run({"lcp", path, "--format", "siconos"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find(path), std::string::npos);
  std::remove(path.c_str());
}

TEST(LcpCommand, BadInputExitsTwo) {
  EXPECT_EQ(run({"lcp"}).code, 2);
  const CliRun s = run({"lcp", siconos("lcp_ortiz.dat"), "--solver", "simplex"});
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.err.find("'--solver' has value 'simplex'"), std::string::npos);
  EXPECT_NE(s.err.find("lemke, murty, bpp, pgs, enum"), std::string::npos);
  EXPECT_EQ(run({"lcp", siconos("lcp_ortiz.dat"), "--format", "csv"}).code, 2);
  EXPECT_EQ(run({"lcp", "/nonexistent.dat"}).code, 2);
  EXPECT_EQ(run({"lcp", siconos("lcp_ortiz.dat"), "--frobnicate"}).code, 2);
  EXPECT_EQ(run({"lcp", "--help"}).code, 0);
}

TEST(LcpCommand, AnEndlessFileIsRefusedAtTheSizeLimit) {
  // `abut lcp /dev/urandom` read for ever (1.8 GB and growing).
  const CliRun r = run({"lcp", "/dev/urandom", "--max-file-mb", "1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/dev/urandom: field 'file' has value 'more than 1048576 bytes'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--max-file-mb"), std::string::npos) << r.err;
  EXPECT_EQ(run({"lcp", siconos("lcp_ortiz.dat"), "--max-order", "3"}).code, 2);  // n = 4
  EXPECT_EQ(run({"lcp", siconos("lcp_ortiz.dat"), "--max-order", "4"}).code, 0);
}

}  // namespace lcp_command_test
}  // namespace abut::cli
