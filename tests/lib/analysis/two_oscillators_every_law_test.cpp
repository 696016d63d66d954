// The two pounding oscillators (tests/support/two_oscillators.hpp, variant D, the paper's
// ground motion, 5 s) run with every registered normal law: each run must finish, pound
// (a positive peak force), and give finite, plausible peaks: within a factor 2 of the
// linear law's (k_c = 1e6 kN/m) for the displacements; a law added to the registry without
// a case here fails the coverage test. A case is a registered name, or "<name>:<variant>"
// for a variant of it (kelvin_voigt:tension, the dashpot pulling while d > 0: its peak
// force is the largest pull or push, checked like the others).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "contact/lcp_solver_registry.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "lib/analysis/transient_analysis.hpp"
#include "lib/io/law_spec.hpp"
#include "lib/recorders/envelope_recorder.hpp"
#include "materials/law_registry.hpp"
#include "tests/support/two_oscillators.hpp"

namespace abut {
namespace two_oscillators_every_law_test {

using nlohmann::json;

// Each law about as stiff as k_c = 1e6 kN/m near 1 mm (Hertz-type k_h sqrt(1 mm) = 1e6),
// the damped ones calibrated for e = 0.6 at the reduced mass 75 t and about 0.3 m/s.
const std::map<std::string, json>& lawCases() {
  static const std::map<std::string, json> cases = {
      {"linear", {{"kc", 1e6}}},
      {"piecewise_linear", {{"points", {{0.0, 0.0}, {0.001, 1000.0}}}, {"beyond", "extend"}}},
      {"hertz", {{"kh", 3.16e7}, {"d_max", 0.01}}},
      {"kelvin_voigt", {{"k", 1e6}, {"e", 0.6}, {"m", 75.0}}},
      {"kelvin_voigt:tension", {{"k", 1e6}, {"e", 0.6}, {"m", 75.0}, {"tension", true}}},
      {"hunt_crossley",
       {{"k", 3.16e7}, {"d_max", 0.01}, {"damping_model", "lankarani_nikravesh"}, {"e", 0.6}, {"v0", 0.3}}},
      {"jankowski", {{"beta", 3.16e7}, {"m", 75.0}, {"d_max", 0.01}, {"e", 0.6}}},
      {"power_dashpot", {{"k", 3.16e7}, {"p", 1.5}, {"alpha", 0.5}, {"m", 75.0}, {"d_max", 0.01}}},
      {"bilinear_impact", {{"k_h", 3.16e7}, {"e", 0.6}, {"delta_m", 0.003}}},
  };
  return cases;
}

struct Peaks {
  double uA, uB, force;
};

Peaks RunWithLaw(const std::string& name) {
  const testing::TwoOscillators s;
  contact::Interface iface("AB", 2);
  const std::string type = name.substr(0, name.find(':'));
  iface.AddPair("p", s.bN, s.gap,
                io::createLaw(materials::NormalLawRegistry::instance(), type, lawCases().at(name), "test", "/law/"));
  const auto solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling(iface, *solver);
  const SparseMatrix B = iface.B();
  auto integ = integrators::makeIntegrator("newmark");
  TransientAnalysis analysis(s.system(), {{0, 1, "A"}, {1, 1, "B"}}, {{testing::paperGroundAcc, Vector::Ones(2)}}, B,
                             &coupling, *integ, {.dt = 5e-4, .duration = 5.0, .step_control = StepControl::kLocate});
  Vector ea(2), eb(2);
  ea << 1, 0;
  eb << 0, 1;
  EnvelopeRecorder env({ResponseQuantity::linear("uA", "m", ea), ResponseQuantity::linear("uB", "m", eb),
                        ResponseQuantity::interfaceForce("N", 0)});
  (void)analysis.Run(env);
  return {env["uA"].peak, env["uB"].peak, env["N"].peak};
}

class TwoOscillatorsWithLaw : public ::testing::TestWithParam<std::string> {};

TEST_P(TwoOscillatorsWithLaw, RunsAndGivesFinitePlausiblePeaks) {
  static const Peaks linear = RunWithLaw("linear");
  const Peaks p = RunWithLaw(GetParam());
  std::printf("%s: peak uA %.4e m, uB %.4e m, N %.4e kN (linear: %.4e, %.4e, %.4e)\n", GetParam().c_str(), p.uA, p.uB,
              p.force, linear.uA, linear.uB, linear.force);
  for (double x : {p.uA, p.uB, p.force}) ASSERT_TRUE(std::isfinite(x));
  EXPECT_GT(p.force, 0.0);  // they pound
  EXPECT_GT(p.uA, 0.5 * linear.uA);
  EXPECT_LT(p.uA, 2.0 * linear.uA);
  EXPECT_GT(p.uB, 0.5 * linear.uB);
  EXPECT_LT(p.uB, 2.0 * linear.uB);
  EXPECT_LT(p.force, 10.0 * linear.force);
}

INSTANTIATE_TEST_SUITE_P(EveryLaw, TwoOscillatorsWithLaw,
                         ::testing::Values("linear", "piecewise_linear", "hertz", "kelvin_voigt",
                                           "kelvin_voigt:tension", "hunt_crossley", "jankowski", "power_dashpot",
                                           "bilinear_impact"));

TEST(TwoOscillatorsWithLawCoverage, EveryBuiltInNormalLawHasACase) {
  for (const std::string& name : materials::NormalLawRegistry::instance().names())
    if (name != "hertzdamp") {  // (the example's law registers itself)
      EXPECT_TRUE(lawCases().count(name)) << name;
    }
}

}  // namespace two_oscillators_every_law_test
}  // namespace abut
