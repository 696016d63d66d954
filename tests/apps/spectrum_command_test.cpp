// `abut spectrum` (apps/cli/spectrum_command.cpp): the JSON equals the library's
// spectrum, the table, the output folder (spectrum.json, .csv, .png), plain records,
// and bad input (exit 2 naming the option and the value).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli/command.hpp"
#include "lib/ground/response_spectrum.hpp"
#include "lib/io/ground_motion_io.hpp"
#include "tests/support/cli_test.hpp"

namespace abut::cli {
namespace spectrum_command_test {

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kElCentro = std::string(ABUT_SHARED_DIR) + "/ground-motions/elCentro.AT2";

class SpectrumCommand : public testing::CliTest {
 protected:
  SpectrumCommand() : CliTest("abut-spectrum-command-test") {}
};

TEST_F(SpectrumCommand, JsonIsTheLibrarysSpectrum) {
  const Outcome r = Run({"spectrum", kElCentro, "--damping", "0.05", "--periods", "0.1:2:5", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["damping"], 0.05);
  const auto periods = j["periods"].get<std::vector<double>>();
  ASSERT_EQ(periods.size(), 5u);
  EXPECT_DOUBLE_EQ(periods.front(), 0.1);
  EXPECT_DOUBLE_EQ(periods.back(), 2.0);
  EXPECT_NEAR(periods[1] / periods[0], std::pow(20.0, 0.25), 1e-12);  // geometric
  const auto record = ReadAt2(kElCentro);
  const ResponseSpectrum s = responseSpectrum(*record, 0.05, periods);
  for (std::size_t k = 0; k < periods.size(); ++k) {
    EXPECT_EQ(j["Sa"][k].get<double>(), s.Sa[k]);
    EXPECT_EQ(j["Sv"][k].get<double>(), s.Sv[k]);
    EXPECT_EQ(j["Sd"][k].get<double>(), s.Sd[k]);
  }
  EXPECT_EQ(j["pga"].get<double>(), s.pga);
  EXPECT_EQ(j["units"]["Sa"], "m/s^2");
  // --record-only drops the free vibration after the record (never a larger peak).
  const Outcome o = Run({"spectrum", kElCentro, "--periods", "0.1:2:5", "--json", "--record-only"});
  ASSERT_EQ(o.code, 0) << o.err;
  const json jo = json::parse(o.out);
  EXPECT_FALSE(jo["free_vibration"].get<bool>());
  for (std::size_t k = 0; k < periods.size(); ++k) EXPECT_LE(jo["Sd"][k].get<double>(), s.Sd[k]);
}

TEST_F(SpectrumCommand, PrintsATableAndWritesTheOutputFolder) {
  const fs::path out = root_ / "spectrum";
  const Outcome r = Run({"spectrum", kElCentro, "--periods", "0.2,0.5,1", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* word : {"PGA", "Sa [m/s^2]", "Sd [m]", "wrote"}) EXPECT_NE(r.out.find(word), std::string::npos) << r.out;
  const json j = json::parse(std::ifstream(out / "spectrum.json"));
  EXPECT_EQ(j["periods"].size(), 3u);
  std::ifstream csv(out / "spectrum.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "T [s],Sa [m/s^2],Sv [m/s],Sd [m]");
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 3);
  const bool png = fs::exists(out / "spectrum.png");
  EXPECT_EQ(png, r.out.find("spectrum.png") != std::string::npos);
}

TEST_F(SpectrumCommand, PlainRecords) {
  // The El Centro samples as a one-column file in g and as two columns "t a" in m/s^2.
  const auto record = ReadAt2(kElCentro);
  std::ostringstream one, two;
  one.precision(17);
  two.precision(17);
  for (std::size_t i = 0; i < record->size(); ++i) {
    one << record->values()[i] << "\n";
    two << record->times()[i] << " " << 9.81 * record->values()[i] << "\n";
  }
  std::ofstream(root_ / "one.txt") << one.str();
  std::ofstream(root_ / "two.txt") << two.str();
  const auto sa = [&](const Args& extra) {
    Args args = {"spectrum", "--periods", "0.5", "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome r = Run(args);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.code == 0 ? json::parse(r.out)["Sa"][0].get<double>() : 0.0;
  };
  const double at2 = sa({kElCentro});
  EXPECT_NEAR(sa({(root_ / "one.txt").string(), "--dt", "0.02", "--in-g"}), at2, 1e-12 * at2);
  EXPECT_NEAR(sa({(root_ / "two.txt").string(), "--format", "plain"}), at2, 1e-9 * at2);
}

TEST_F(SpectrumCommand, BadInputNamesTheOptionAndTheValue) {
  const std::pair<Args, std::pair<std::string, std::string>> cases[] = {
      {{"--periods", "0:2:5"}, {"--periods", "0:2:5"}},
      {{"--periods", "-1:2:5"}, {"--periods", "-1:2:5"}},
      {{"--periods", "2:1:5"}, {"--periods", "2:1:5"}},
      {{"--periods", "1:1:5"}, {"--periods", "1:1:5"}},
      {{"--periods", "0.1:2:0"}, {"--periods", "0.1:2:0"}},
      {{"--periods", "0.1:2:x"}, {"--periods", "0.1:2:x"}},
      {{"--periods", "0.1:2"}, {"--periods", "0.1:2"}},
      {{"--periods", "0.5,-1"}, {"--periods", "-1"}},
      {{"--periods", "0"}, {"--periods", "0"}},
      {{"--damping", "1"}, {"--damping", "1"}},
      {{"--damping", "-0.1"}, {"--damping", "-0.1"}},
      {{"--damping", "abc"}, {"--damping", "abc"}},
      {{"--format", "csv"}, {"--format", "csv"}},
      {{"--dt", "0.01"}, {"--dt", "0.01"}},  // an AT2 record says its DT
      {{"--bogus"}, {"argument", "--bogus"}},
  };
  for (const auto& [extra, expected] : cases) {
    Args args = {"spectrum", kElCentro};
    args.insert(args.end(), extra.begin(), extra.end());
    const Outcome r = Run(args);
    EXPECT_EQ(r.code, 2) << extra[0] << " " << r.err;
    EXPECT_NE(r.err.find("'" + expected.first + "'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'" + expected.second + "'"), std::string::npos) << r.err;
  }
  // A missing record, a malformed one, none at all.
  Outcome r = Run({"spectrum", (root_ / "missing.AT2").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing.AT2"), std::string::npos) << r.err;
  std::ofstream(root_ / "broken.AT2") << "header\nNPTS=  3, DT= .0100 SEC\n0.1 zz 0.3\n";
  r = Run({"spectrum", (root_ / "broken.AT2").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("broken.AT2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("zz"), std::string::npos) << r.err;
  r = Run({"spectrum"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("RECORD"), std::string::npos) << r.err;
  // Nothing is written for bad input.
  r = Run({"spectrum", kElCentro, "--damping", "2", "--out", (root_ / "never").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(root_ / "never"));
}

}  // namespace spectrum_command_test
}  // namespace abut::cli
