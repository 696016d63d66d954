// `abut impact` (apps/cli/impact_command.cpp): the JSON it prints against the
// Kelvin-Voigt closed forms (by default the dashpot never pulls: the force-based
// separation of Schwager & Poeschel 2007; with "tension": true the classical
// e = target, t_c = pi / omega_d; materials/normal_law_kelvin_voigt.hpp), the text
// output, and bad input (exit 2 naming the option and the value).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "apps/cli/command.hpp"
#include "materials/normal_law_kelvin_voigt.hpp"
#include "tests/support/cli_test.hpp"

namespace abut::cli {
namespace impact_command_test {

using nlohmann::json;
using std::numbers::pi;

class ImpactCommand : public testing::CliTest {
 protected:
  ImpactCommand() : CliTest("abut-impact-command-test") {}
};

const std::string kKelvinVoigt = R"({"type": "kelvin_voigt", "k": 1e6, "e": 0.6, "m": 50})";

TEST_F(ImpactCommand, JsonMatchesTheKelvinVoigtClosedForm) {
  const Outcome r = Run({"impact", "--law", kKelvinVoigt, "--m1", "100", "--m2", "100", "--v0", "2", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key : {"restitution", "contact_time", "peak_force", "max_penetration", "energy_lost", "dt",
                          "estimated_error"})
    ASSERT_TRUE(j[key].is_number()) << key;
  // xi from e = 0.6 by the classical calibration, then the no-tension closed form.
  const double xi = materials::KelvinVoigtLaw::dampingRatioForRestitution(0.6);
  const double omega = std::sqrt(1e6 / 50.0), s = std::sqrt(1.0 - xi * xi);
  const double phi = pi - std::atan2(2.0 * xi * s, 1.0 - 2.0 * xi * xi);
  const double t_c = phi / (omega * s);
  const double e = std::exp(-xi * omega * t_c) * std::abs(std::cos(phi) - xi / s * std::sin(phi));
  const double err = j["estimated_error"].get<double>();
  EXPECT_LT(err, 1e-4 * e);
  EXPECT_NEAR(j["restitution"].get<double>(), e, 2.0 * err + 1e-9);
  EXPECT_GT(j["restitution"].get<double>(), 0.6 + 0.01);  // not the target of the tension-allowed model
  EXPECT_NEAR(j["contact_time"].get<double>(), t_c, 1e-4 * t_c);
  // Energy lost = m_r (1 - e^2) v0^2 / 2 (to 1e-5 of the 200 kJ, see two_mass_impact_test.cpp),
  // and to the closed form's e within d(energy)/de = m_r e v0^2 times e's tolerance.
  const double e_run = j["restitution"].get<double>();
  EXPECT_NEAR(j["energy_lost"].get<double>(), 50.0 * (1.0 - e_run * e_run) * 4.0 / 2.0, 1e-5 * 200.0);
  EXPECT_NEAR(j["energy_lost"].get<double>(), 50.0 * (1.0 - e * e) * 4.0 / 2.0, 50.0 * e * 4.0 * (2.0 * err + 1e-9) + 2e-3);
  EXPECT_LE(j["dt"].get<double>(), pi / omega / 400.0);  // at least one halving from t_c / 200
}

// "tension": true: the classical Kelvin-Voigt, whose e is the calibration's target (0.6)
// and t_c = pi / omega_d (tolerances as above; t_c: see
// tests/lib/studies/two_mass_impact_kelvin_voigt_tension_test.cpp).
TEST_F(ImpactCommand, JsonWithTensionMatchesTheClassicalClosedForm) {
  const std::string law = R"({"type": "kelvin_voigt", "k": 1e6, "e": 0.6, "m": 50, "tension": true})";
  const Outcome r = Run({"impact", "--law", law, "--m1", "100", "--m2", "100", "--v0", "2", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  const double xi = materials::KelvinVoigtLaw::dampingRatioForRestitution(0.6);
  const double omega_d = std::sqrt(1e6 / 50.0) * std::sqrt(1.0 - xi * xi);
  const double err = j["estimated_error"].get<double>();
  EXPECT_LT(err, 1e-4 * 0.6);
  EXPECT_NEAR(j["restitution"].get<double>(), 0.6, 2.0 * err);
  EXPECT_NEAR(j["contact_time"].get<double>(), pi / omega_d, 2e-4 * pi / omega_d);
  EXPECT_NEAR(j["energy_lost"].get<double>(), 50.0 * (1.0 - 0.36) * 4.0 / 2.0, 50.0 * 0.6 * 4.0 * 2.0 * err + 2e-3);
}

TEST_F(ImpactCommand, PrintsTheResultAsText) {
  const Outcome r = Run({"impact", "--law", R"({"type": "linear", "kc": 1e6})", "--m1", "100", "--m2", "100", "--v0",
                         "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* word : {"restitution", "contact time", "peak force", "max penetration", "energy lost", "'linear'"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word << "\n" << r.out;
}

TEST_F(ImpactCommand, BadInputExitsTwoNamingTheOptionAndValue) {
  const std::string law = R"({"type": "linear", "kc": 1e6})";
  struct Case {
    Args args;
    std::string option, value;
  };
  const Case cases[] = {
      {{"--law", law, "--m1", "0", "--m2", "1", "--v0", "1"}, "--m1", "0"},
      {{"--law", law, "--m1", "1", "--m2", "-3", "--v0", "1"}, "--m2", "-3"},
      {{"--law", law, "--m1", "1", "--m2", "1", "--v0", "0"}, "--v0", "0"},
      {{"--law", law, "--m1", "1", "--m2", "1", "--v0", "fast"}, "--v0", "fast"},
      {{"--law", "{not json", "--m1", "1", "--m2", "1", "--v0", "1"}, "--law", "{not json"},
      {{"--law", R"({"type": "linear", "kc": -5})", "--m1", "1", "--m2", "1", "--v0", "1"}, "--law/kc", "-5"},
      {{"--law", R"({"type": "nonesuch"})", "--m1", "1", "--m2", "1", "--v0", "1"}, "--law/type", "nonesuch"},
      {{"--law", R"({"type": "kelvin_voigt", "k": 1e6, "e": 1.5, "m": 1})", "--m1", "1", "--m2", "1", "--v0", "1"},
       "--law/e", "1.5"},
      {{"--law", R"({"type": "kelvin_voigt", "k": 1e6, "c": 100, "tension": "yes"})", "--m1", "1", "--m2", "1", "--v0",
        "1"},
       "--law/tension", "\"yes\""},
      {{"--law", R"({"type": "linear", "kc": 1e6, "tension": true})", "--m1", "1", "--m2", "1", "--v0", "1"},
       "--law/tension", "true"},
      {{"--law", law, "--m1", "1", "--m2", "1"}, "--v0", "(missing)"},
      // hunt_crossley: chi, n, e and v0 of the calibration, the damping model
      {{"--law", R"({"type": "hunt_crossley", "k": 1e7, "d_max": 0.01, "chi": -2})", "--m1", "1", "--m2", "1", "--v0",
        "1"},
       "--law/chi", "-2"},
      {{"--law", R"({"type": "hunt_crossley", "k": 1e7, "d_max": 0.01, "chi": 2, "n": 0.5})", "--m1", "1", "--m2", "1",
        "--v0", "1"},
       "--law/n", "0.5"},
      {{"--law", R"({"type": "hunt_crossley", "k": 1e7, "d_max": 0.01, "damping_model": "flores", "e": 0, "v0": 1})",
        "--m1", "1", "--m2", "1", "--v0", "1"},
       "--law/e", "0"},
      {{"--law",
        R"({"type": "hunt_crossley", "k": 1e7, "d_max": 0.01, "damping_model": "hunt_crossley", "e": 0.5, "v0": -1})",
        "--m1", "1", "--m2", "1", "--v0", "1"},
       "--law/v0", "-1"},
      {{"--law", R"({"type": "hunt_crossley", "k": 1e7, "d_max": 0.01, "damping_model": "hertz", "e": 0.5, "v0": 1})",
        "--m1", "1", "--m2", "1", "--v0", "1"},
       "--law/damping_model", "\"hertz\""},  // (a string value is shown as JSON)
      {{"--law", R"({"type": "jankowski", "beta": 1e7, "m": 0.5, "d_max": 0.01, "e": 1.5})", "--m1", "1", "--m2", "1",
        "--v0", "1"},
       "--law/e", "1.5"},
      {{"--law", R"({"type": "bilinear_impact", "k1": 1e6, "k2": 2e6, "delta_y": 0.001})", "--m1", "1", "--m2", "1",
        "--v0", "1"},
       "--law/k2", "2000000"},
  };
  for (const Case& c : cases) {
    Args args = {"impact"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Outcome r = Run(args);
    EXPECT_EQ(r.code, 2) << c.option << " " << r.err;
    EXPECT_NE(r.err.find("'" + c.option + "'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'" + c.value + "'"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST_F(ImpactCommand, IsListedInTheHelp) {
  const Outcome r = Run({"--help"});
  EXPECT_NE(r.out.find("impact"), std::string::npos);
  const Outcome h = Run({"impact", "--help"});
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("kelvin_voigt"), std::string::npos);
}

}  // namespace impact_command_test
}  // namespace abut::cli
