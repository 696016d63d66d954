// Law registries: creation by name from JSON, error paths naming the field, and
// registration of a law defined outside the library (here, in this file), which
// also passes the NormalLaw contract (tests/contracts/normal_law_contract.hpp).
#include "materials/law_registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>

#include "lib/core/errors.hpp"
#include "lib/io/law_spec.hpp"
#include "materials/normal_law_hertz.hpp"
#include "materials/normal_law_kelvin_voigt.hpp"
#include "materials/normal_law_piecewise_linear.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"
#include "tests/contracts/normal_law_contract.hpp"

namespace abut::materials {
namespace law_spec_test {

using io::createLaw;
using io::createLawFromSpec;

using nlohmann::json;

// A user's law, defined outside the library: the Hertzdamp impact law of
// Muthukumar and DesRoches, p = k_h d^1.5 + damping, with its elastic part
// linearised into N secant segments (the damping c_n is the law's contact damping).
class HertzDampLaw final : public NormalLaw {
 public:
  HertzDampLaw(double kh, double d_max, int n, double c) : kh_(kh), d_max_(d_max), n_(n), c_(c) {
    std::vector<double> d, p;
    for (int j = 0; j <= n; ++j) {
      d.push_back(d_max * j / n);
      p.push_back(kh * std::pow(d.back(), 1.5));
    }
    form_ = PiecewiseLinearForm::fromPoints(d, p, (p[n] - p[n - 1]) / (d[n] - d[n - 1]));
  }
  std::string name() const override { return "hertzdamp"; }
  std::unique_ptr<NormalLaw> clone() const override { return std::make_unique<HertzDampLaw>(*this); }

 private:
  const PiecewiseLinearForm& doPiecewise() const override { return form_; }
  double doDampingCoefficient() const override { return c_; }
  double kh_, d_max_;
  int n_;
  double c_;
  PiecewiseLinearForm form_;
};

TEST(LawRegistry, CreatesTheBuiltInLawsByName) {
  auto& reg = NormalLawRegistry::instance();
  EXPECT_TRUE(reg.contains("piecewise_linear"));
  EXPECT_TRUE(reg.contains("linear"));
  EXPECT_TRUE(reg.contains("hertz"));
  auto lin = createLaw(reg, "linear", {{"kc", 1e6}});
  EXPECT_EQ(lin->name(), "linear");
  EXPECT_EQ(lin->force(0.001), 1000.0);
  auto pl = createLaw(reg, "piecewise_linear",
                       {{"points", {{0, 0}, {0.0006, 1125}, {0.003, 0}}}, {"fracture_memory", true}, {"damping", 10.0}});
  EXPECT_EQ(pl->name(), "piecewise_linear");
  EXPECT_NEAR(pl->force(0.0006), 1125.0, 1e-9);
  EXPECT_EQ(pl->dampingCoefficient(), 10.0);
  EXPECT_EQ(dynamic_cast<PiecewiseLinearLaw&>(*pl).breakPenetration(), 0.003);
  auto hz = createLawFromSpec(reg, {{"type", "hertz"}, {"kh", 2e7}, {"d_max", 0.01}, {"segments", 8}});
  EXPECT_EQ(hz->piecewise().numKinks(), 8);
  auto& treg = TangentialLawRegistry::instance();
  auto c = createLaw(treg, "coulomb", {{"f", 0.4}, {"kt", 1.875e6}});
  EXPECT_EQ(c->coefficient(), 0.4);
  EXPECT_EQ(c->numTangents(), 1);
  auto c3 = createLaw(treg, "coulomb", {{"f", 0.2}, {"stick", "rigid"}, {"tangents", 2}, {"directions", 12}});
  EXPECT_TRUE(c3->rigidStick());
  EXPECT_EQ(c3->directions().cols(), 12);
}

// Runs `make` and returns the InputError's (field, message).
template <class F>
std::pair<std::string, std::string> inputError(F make) {
  try {
    (void)make();
  } catch (const InputError& e) {
    return {e.field(), e.what()};
  }
  return {"(no error)", ""};
}

TEST(LawRegistry, ErrorsNameTheFieldAndTheValue) {
  auto& reg = NormalLawRegistry::instance();
  auto [f1, m1] = inputError([&] { return createLaw(reg, "hertzz", {{"kh", 1}}, "scene.json", "/law/"); });
  EXPECT_EQ(f1, "/law/type");
  EXPECT_NE(m1.find("hertzz"), std::string::npos);
  EXPECT_NE(m1.find("scene.json"), std::string::npos);
  auto [f2, m2] = inputError([&] { return createLaw(reg, "linear", {{"kc", 1e6}, {"kk", 2}}); });
  EXPECT_EQ(f2, "kk");  // unknown parameter
  auto [f3, m3] = inputError([&] { return createLaw(reg, "linear", json::object()); });
  EXPECT_EQ(f3, "kc");  // missing
  EXPECT_NE(m3.find("missing"), std::string::npos);
  auto [f4, m4] = inputError([&] { return createLaw(reg, "linear", {{"kc", "stiff"}}); });
  EXPECT_EQ(f4, "kc");  // wrong type
  EXPECT_NE(m4.find("stiff"), std::string::npos);
  auto [f5, m5] = inputError([&] { return createLaw(reg, "linear", {{"kc", -5}}); });
  EXPECT_EQ(f5, "kc");  // invalid value, checked by the law
  EXPECT_NE(m5.find("-5"), std::string::npos);
  auto [f6, m6] = inputError([&] { return createLaw(reg, "piecewise_linear", {{"points", {{0, 0}, {0.001, 10}, {0.0005, 20}}}}); });
  EXPECT_EQ(f6, "points");
  EXPECT_NE(m6.find("0.0005"), std::string::npos);
  auto [f7, m7] = inputError([&] { return createLaw(reg, "piecewise_linear", {{"points", 3}}); });
  EXPECT_EQ(f7, "points");
  auto [f8, m8] = inputError([&] { return createLaw(reg, "hertz", {{"kh", 1e7}, {"d_max", 0.01}, {"segments", 2.5}}); });
  EXPECT_EQ(f8, "segments");
  auto [f9, m9] = inputError([&] { return createLaw(reg, "piecewise_linear", {{"points", {{0, 0}, {1, 1}}}, {"beyond", "forever"}}); });
  EXPECT_EQ(f9, "beyond");
  auto [f10, m10] = inputError([&] { return createLaw(reg, "linear", json::array({1, 2})); });
  EXPECT_EQ(f10, "parameters");
  auto [f11, m11] = inputError([&] { return createLaw(TangentialLawRegistry::instance(), "coulomb", {{"f", 0.4}}); });
  EXPECT_EQ(f11, "kt");  // elastic stick needs kt
  auto [f12, m12] = inputError([&] { return createLaw(TangentialLawRegistry::instance(), "coulomb", {{"f", 0.4}, {"stick", "rigid"}, {"kt", 5}}); });
  EXPECT_EQ(f12, "kt");  // kt is not read with rigid stick: unknown
  auto [f13, m13] = inputError([&] { return createLawFromSpec(reg, {{"kc", 1}}); });
  EXPECT_EQ(f13, "law");
}

TEST(LawRegistry, RegisteringAUserLawIsOneCall) {
  auto& reg = NormalLawRegistry::instance();
  ASSERT_FALSE(reg.contains("hertzdamp"));
  // The one call:
  reg.Add("hertzdamp", [](LawParameters& p) {
    return std::make_unique<HertzDampLaw>(p.number("kh"), p.number("d_max"), p.integer("segments", 10),
                                          p.number("damping", 0.0));
  });
  auto law = createLaw(reg, "hertzdamp", {{"kh", 2e7}, {"d_max", 0.01}, {"segments", 4}, {"damping", 50.0}});
  EXPECT_EQ(law->name(), "hertzdamp");
  EXPECT_EQ(law->dampingCoefficient(), 50.0);
  // Nodes of the linearisation are exact.
  EXPECT_NEAR(law->force(0.005), 2e7 * std::pow(0.005, 1.5), 1e-9 * 2e7 * std::pow(0.01, 1.5));
  // Unknown parameters are rejected for user laws too.
  EXPECT_THROW((void)createLaw(reg, "hertzdamp", {{"kh", 2e7}, {"d_max", 0.01}, {"cn", 1}}), InputError);
  // A name can be registered once.
  EXPECT_THROW(reg.Add("hertzdamp", [](LawParameters&) { return std::unique_ptr<NormalLaw>(); }), InputError);
  EXPECT_THROW(reg.Add("", [](LawParameters&) { return std::unique_ptr<NormalLaw>(); }), InputError);
}

// The user's law under the contract every NormalLaw passes.
struct UserHertzDamp {
  static std::unique_ptr<NormalLaw> make() { return std::make_unique<HertzDampLaw>(3.16e7, 0.005, 10, 80.0); }
};

// "kelvin_voigt" from a scene's "normal_law": k with c, or c from a target e and the
// reduced mass m (c = 2 xi sqrt(k m), xi = -ln e / sqrt(pi^2 + ln^2 e)); one way only.
TEST(LawRegistry, KelvinVoigtFromKAndCOrFromRestitution) {
  auto& reg = NormalLawRegistry::instance();
  const auto direct = createLawFromSpec(reg, json{{"type", "kelvin_voigt"}, {"k", 1e6}, {"c", 500.0}});
  EXPECT_EQ(direct->name(), "kelvin_voigt");
  EXPECT_EQ(direct->force(0.001), 1000.0);
  EXPECT_EQ(direct->force(-0.001), 0.0);
  EXPECT_EQ(direct->dampingCoefficient(), 500.0);
  const auto calibrated = createLawFromSpec(reg, json{{"type", "kelvin_voigt"}, {"k", 1e6}, {"e", 0.5}, {"m", 50.0}});
  const double ln_e = std::log(0.5), xi = -ln_e / std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e);
  EXPECT_NEAR(calibrated->dampingCoefficient(), 2.0 * xi * std::sqrt(1e6 * 50.0), 1e-9);
  EXPECT_EQ(createLawFromSpec(reg, json{{"type", "kelvin_voigt"}, {"k", 1e6}, {"e", 1.0}, {"m", 50.0}})
                ->dampingCoefficient(),
            0.0);
  const std::pair<json, std::string> bad[] = {
      {{{"k", 1e6}}, "/law/c"},                                 // neither c nor e
      {{{"k", 1e6}, {"c", 5.0}, {"e", 0.5}}, "/law/e"},         // both
      {{{"k", 1e6}, {"c", 5.0}, {"m", 5.0}}, "/law/m"},         // both
      {{{"k", 1e6}, {"e", 0.0}, {"m", 5.0}}, "/law/e"},         // e out of (0, 1]
      {{{"k", 1e6}, {"e", 1.2}, {"m", 5.0}}, "/law/e"},
      {{{"k", 1e6}, {"e", 0.5}}, "/law/m"},                     // e without m
      {{{"k", 1e6}, {"e", 0.5}, {"m", -1.0}}, "/law/m"},
      {{{"k", -1.0}, {"e", 0.5}, {"m", 1.0}}, "/law/k"},
      {{{"k", 0.0}, {"c", 1.0}}, "/law/k"},
      {{{"k", 1e6}, {"c", -1.0}}, "/law/c"},
      {{{"k", 1e6}, {"c", 1.0}, {"kc", 1.0}}, "/law/kc"},       // unknown parameter
      {{{"k", 1e6}, {"c", 1.0}, {"tension", "yes"}}, "/law/tension"},  // not a boolean
      {{{"k", 1e6}, {"c", 1.0}, {"tension", 1}}, "/law/tension"},
  };
  for (const auto& [params, field] : bad) {
    try {
      (void)createLaw(reg, "kelvin_voigt", params, "scene.json", "/law/");
      ADD_FAILURE() << params.dump();
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << params.dump() << ": " << e.what();
      EXPECT_EQ(e.source(), "scene.json");
    }
  }
}

// "tension": the classical Kelvin-Voigt (the dashpot may pull while d > 0); default false.
// The same elastic force and dashpot either way; only allowsTension() differs. Other laws
// have no such parameter (InputError naming it).
TEST(LawRegistry, KelvinVoigtTensionIsABooleanOption) {
  auto& reg = NormalLawRegistry::instance();
  const auto plain = createLawFromSpec(reg, json{{"type", "kelvin_voigt"}, {"k", 1e6}, {"c", 500.0}});
  EXPECT_FALSE(plain->allowsTension());
  for (const bool tension : {false, true}) {
    const auto law = createLawFromSpec(reg, json{{"type", "kelvin_voigt"}, {"k", 1e6}, {"c", 500.0}, {"tension", tension}});
    EXPECT_EQ(law->allowsTension(), tension);
    EXPECT_EQ(dynamic_cast<const KelvinVoigtLaw&>(*law).tension(), tension);
    EXPECT_EQ(law->force(0.001), 1000.0);
    EXPECT_EQ(law->force(-0.001), 0.0);
    EXPECT_EQ(law->dampingCoefficient(), 500.0);
  }
  const auto calibrated =
      createLawFromSpec(reg, json{{"type", "kelvin_voigt"}, {"k", 1e6}, {"e", 0.5}, {"m", 50.0}, {"tension", true}});
  EXPECT_TRUE(calibrated->allowsTension());
  EXPECT_EQ(calibrated->dampingCoefficient(), KelvinVoigtLaw::dampingForRestitution(1e6, 50.0, 0.5));
  for (const auto& [type, params] : {std::pair<std::string, json>{"linear", {{"kc", 1e6}, {"tension", true}}},
                                     std::pair<std::string, json>{"hertz", {{"kh", 1e7}, {"d_max", 0.01}, {"tension", true}}}}) {
    try {
      (void)createLaw(reg, type, params, "scene.json", "/law/");
      ADD_FAILURE() << type;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "/law/tension") << type << ": " << e.what();
    }
  }
}

// "hunt_crossley" and "jankowski": chi / xi directly or from a target e (with v0 and a
// damping_model for Hunt-Crossley); bad input names the field.
TEST(LawRegistry, HuntCrossleyAndJankowskiFromTheirParametersOrFromRestitution) {
  auto& reg = NormalLawRegistry::instance();
  const auto direct = createLawFromSpec(reg, json{{"type", "hunt_crossley"}, {"k", 1e7}, {"d_max", 0.01}, {"chi", 2e6}});
  EXPECT_EQ(direct->name(), "hunt_crossley");
  EXPECT_TRUE(direct->hasDamping());
  EXPECT_EQ(direct->dampingCoefficient(), 0.0);
  const auto flores = createLawFromSpec(reg, json{{"type", "hunt_crossley"}, {"k", 1e7}, {"d_max", 0.01},
                                                  {"damping_model", "flores"}, {"e", 0.5}, {"v0", 2.0}});
  flores->SetTrialPenetration(0.004);
  flores->Commit();
  EXPECT_NEAR(flores->dampingCoefficient(), 1e7 * 8.0 * 0.5 / (5.0 * 0.5 * 2.0) * std::pow(0.004, 1.5), 1e-9);
  const auto jk = createLawFromSpec(reg, json{{"type", "jankowski"}, {"beta", 1e7}, {"m", 50.0}, {"d_max", 0.01}, {"e", 0.5}});
  EXPECT_EQ(jk->name(), "jankowski");
  EXPECT_TRUE(jk->hasDamping());
  const auto pd = createLawFromSpec(reg, json{{"type", "power_dashpot"}, {"k", 1e7}, {"p", 2.0}, {"alpha", 0.3},
                                              {"m", 50.0}, {"d_max", 0.01}, {"linearisation", "extrapolated"}});
  EXPECT_EQ(pd->name(), "power_dashpot");
  EXPECT_TRUE(pd->hasDamping());
  const std::tuple<std::string, json, std::string> bad[] = {
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.01}}, "/law/chi"},  // neither chi nor a model
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.01}, {"chi", 1.0}, {"e", 0.5}}, "/law/e"},  // both
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.01}, {"chi", -1.0}}, "/law/chi"},
      {"hunt_crossley", {{"k", 0.0}, {"d_max", 0.01}, {"chi", 1.0}}, "/law/k"},
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.0}, {"chi", 1.0}}, "/law/d_max"},
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.01}, {"chi", 1.0}, {"n", 4.0}}, "/law/n"},
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.01}, {"chi", 1.0}, {"segments", 0}}, "/law/segments"},
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.01}, {"chi", 1.0}, {"linearisation", "implicit"}}, "/law/linearisation"},
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.01}, {"damping_model", "x"}, {"e", 0.5}, {"v0", 1.0}}, "/law/damping_model"},
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.01}, {"damping_model", "flores"}, {"e", 0.0}, {"v0", 1.0}}, "/law/e"},
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.01}, {"damping_model", "flores"}, {"e", 1.5}, {"v0", 1.0}}, "/law/e"},
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.01}, {"damping_model", "flores"}, {"e", 0.5}, {"v0", 0.0}}, "/law/v0"},
      {"hunt_crossley", {{"k", 1e7}, {"d_max", 0.01}, {"damping_model", "flores"}, {"e", 0.5}}, "/law/v0"},
      {"jankowski", {{"beta", 1e7}, {"m", 50.0}, {"d_max", 0.01}}, "/law/xi"},
      {"jankowski", {{"beta", 1e7}, {"m", 50.0}, {"d_max", 0.01}, {"e", -0.5}}, "/law/e"},
      {"jankowski", {{"beta", 1e7}, {"m", 50.0}, {"d_max", 0.01}, {"xi", 0.2}, {"e", 0.5}}, "/law/e"},
      {"jankowski", {{"beta", 1e7}, {"m", 0.0}, {"d_max", 0.01}, {"xi", 0.2}}, "/law/m"},
      {"jankowski", {{"beta", -1.0}, {"m", 5.0}, {"d_max", 0.01}, {"xi", 0.2}}, "/law/beta"},
      {"power_dashpot", {{"k", 1e7}, {"p", 1.5}, {"m", 5.0}, {"d_max", 0.01}}, "/law/alpha"},  // missing
      {"power_dashpot", {{"k", 1e7}, {"p", 3.5}, {"alpha", 0.2}, {"m", 5.0}, {"d_max", 0.01}}, "/law/p"},
      {"power_dashpot", {{"k", 1e7}, {"p", 1.5}, {"alpha", -0.2}, {"m", 5.0}, {"d_max", 0.01}}, "/law/alpha"},
      {"power_dashpot", {{"k", 0.0}, {"p", 1.5}, {"alpha", 0.2}, {"m", 5.0}, {"d_max", 0.01}}, "/law/k"},
      {"power_dashpot", {{"k", 1e7}, {"p", 1.5}, {"alpha", 0.2}, {"m", 0.0}, {"d_max", 0.01}}, "/law/m"},
      {"power_dashpot", {{"k", 1e7}, {"p", 1.5}, {"alpha", 0.2}, {"m", 5.0}, {"d_max", 0.01}, {"linearisation", "x"}},
       "/law/linearisation"},
  };
  for (const auto& [name, params, field] : bad) {
    try {
      (void)createLaw(reg, name, params, "scene.json", "/law/");
      ADD_FAILURE() << name << " " << params.dump();
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << name << " " << params.dump() << ": " << e.what();
    }
  }
}

}  // namespace law_spec_test
}  // namespace abut::materials

namespace abut::contracts {
INSTANTIATE_TYPED_TEST_SUITE_P(UserLaw, NormalLawContract, ::testing::Types<materials::law_spec_test::UserHertzDamp>);
}  // namespace abut::contracts
