// A contact law defined OUTSIDE the library and plugged in by one registration:
// the Hertzdamp impact law of Muthukumar and DesRoches (2006), linearised.
//
//   Hertzdamp:   p = k_h d^{3/2} + c_h d^{3/2} d'   (c_h from the restitution e)
//   linearised:  p = p_N(d) + c_n d'   while p_N(d) > 0,
//     p_N: k_h d^{3/2} through N secants up to d_max (the library's PiecewiseLinearForm);
//     c_n: the Kelvin dashpot that gives the restitution e for an impact of the
//          effective mass m_eff on the secant stiffness k_s = k_h sqrt(d_design):
//          c_n = 2 xi sqrt(k_s m_eff),  xi = -ln e / sqrt(pi^2 + ln^2 e)
//          (Anagnostopoulos 1988).
// The law class (hertzdamp_law.hpp, beside this file) derives from materials::NormalLaw
// and passes the NormalLaw contract (tests/apps/hertzdamp_law_test.cpp); the contact problem,
// the analysis and the scene reader do not change. The program registers it as
// "hertzdamp", creates it by name from JSON parameters (as a scene file would),
// runs the two pounding oscillators of ../shared/scenes/two-oscillators.md
// (variant U: no structural damping, so only the contact dissipates) and checks
// the measured coefficient of restitution of the first impact against e.
//
// Sample run:  ./build/bin/hertzdamp_pounding
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "apps/examples/hertzdamp_law.hpp"
#include "contact/interface.hpp"
#include "contact/lcp_solver_registry.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "lib/analysis/transient_analysis.hpp"
#include "lib/ground/ground_motion_analytic_decaying_sine.hpp"
#include "lib/io/law_spec.hpp"

namespace {

using abut::examples::HertzdampLaw;

// Relative velocity just before and just after the first contact episode.
struct RestitutionProbe final : abut::Recorder {
  double v_in = 0.0, v_out = 0.0;
  bool in = false, done = false;
  double v_prev = 0.0;
  void Record(const abut::StepSample& s) override {
    const double v_rel = (*s.v)(0) - (*s.v)(1);
    const bool contact = s.r && s.r->size() > 0 && (*s.r)(0) > 0.0;
    if (!done && contact && !in) v_in = v_prev, in = true;
    if (!done && !contact && in) v_out = v_rel, done = true;
    v_prev = v_rel;
  }
};

}  // namespace

int main() {
  using namespace abut;
  // --- 1. Register the law: one call, nothing else in the library changes -----
  materials::NormalLawRegistry::instance().Add("hertzdamp", [](materials::LawParameters& p) {
    HertzdampLaw::Parameters q{p.number("kh"), p.number("d_max"), p.integer("segments", 20), p.number("e"),
                               p.number("m_eff"), p.number("d_design")};
    if (!(q.e > 0.0 && q.e <= 1.0)) p.Fail("e", fmt::format("{}", q.e), "a restitution coefficient in (0, 1]");
    return std::make_unique<HertzdampLaw>(q);
  });

  // --- 2. The two oscillators (t, kN/m), no structural damping ------------------
  const double mA = 100.0, mB = 300.0, m_eff = mA * mB / (mA + mB), e = 0.65;
  Matrix Md = Matrix::Zero(2, 2), Kd = Matrix::Zero(2, 2);
  Md.diagonal() << mA, mB;
  Kd.diagonal() << 40000.0, 60000.0;
  const SparseMatrix M = Md.sparseView(), K = Kd.sparseView(), C(2, 2);

  // --- 3. The interface: one pair, the law created by name (as a scene file does)
  contact::Interface iface("A-B", 2);
  Vector bN(2);
  bN << 1.0, -1.0;  // approach = uA - uB
  auto law = io::createLaw(materials::NormalLawRegistry::instance(), "hertzdamp", {{"kh", 3.16e7}, {"d_max", 0.005}, {"segments", 40}, {"e", e}, {"m_eff", m_eff}, {"d_design", 1e-3}},
      "hertzdamp_pounding", "/law/");
  const double c_n = dynamic_cast<const HertzdampLaw&>(*law).damping();
  iface.AddPair("p", bN, 0.005, std::move(law));

  // --- 4. Analysis: Newmark, event location so each contact phase is one status --
  const auto solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling(iface, *solver);
  const SparseMatrix B = iface.B();
  auto integrator = integrators::makeIntegrator("newmark");
  const AnalyticDecayingSine ground;
  TransientAnalysis analysis({&M, &C, &K}, {{0, 1, "A"}, {1, 1, "B"}},
                             {{[&](double t) { return ground.acceleration(t); }, Vector::Ones(2)}}, B, &coupling,
                             *integrator, {.dt = 1e-4, .duration = 1.0, .step_control = StepControl::kLocate});
  RestitutionProbe probe;
  const auto stats = analysis.Run(probe);

  // --- 5. Report --------------------------------------------------------------
  const double measured = -probe.v_out / probe.v_in;
  std::printf("hertzdamp: c_n = %.1f kN s/m; first impact: approach speed %.4f m/s, rebound %.4f m/s\n", c_n,
              probe.v_in, probe.v_out);
  std::printf("restitution: target e = %.3f, measured %.3f (%ld steps, %ld event sub-steps)\n", e, measured,
              stats.steps, stats.substeps);
  // The Kelvin relation is exact for a linear spring; on the Hertz curve the
  // contact stiffness varies with d, so the restitution differs by some percent.
  return probe.done && std::abs(measured - e) < 0.1 * e ? 0 : 1;
}
