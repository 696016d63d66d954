// Stability at the extremes (issue 6): time steps, contact stiffness, gaps,
// friction, P-Delta, mass ratios and very long runs. Every case asserts a bound,
// a limit it must approach, or the error it must raise. The scenes are the two
// pounding oscillators of ../shared/scenes/two-oscillators.md (variant D unless
// said), built directly as 2-DOF systems.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "contact/lcp_solver_registry.hpp"
#include "elements/frame_element.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "lib/analysis/transient_analysis.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/scene_file.hpp"
#include "lib/model/assembly.hpp"
#include "lib/scene/scene_runner.hpp"
#include "lib/studies/exact_pounding_solver.hpp"
#include "materials/elastic_section.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"
#include "tests/support/two_oscillators.hpp"

namespace abut {
namespace extremes_test {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

const auto groundAcc = testing::paperGroundAcc;

// tests/support/two_oscillators.hpp: (masses, stiffnesses, damped).
struct Oscillators : testing::TwoOscillators {
  Oscillators(double mA = 100, double mB = 300, double kA = 40000, double kB = 60000, bool damped = true)
      : TwoOscillators(damped, mA, mB, kA, kB) {}
};

struct Peaks final : Recorder {
  double uA = 0, uB = 0, N = 0, minN = 0;
  bool finite = true;
  void Record(const StepSample& s) override {
    finite = finite && s.u->allFinite();
    uA = std::max(uA, std::abs((*s.u)(0)));
    uB = std::max(uB, std::abs((*s.u)(1)));
    if (s.r && s.r->size() > 0) N = std::max(N, (*s.r)(0)), minN = std::min(minN, (*s.r)(0));
  }
};

Peaks run(const Oscillators& o, const std::string& integrator, double dt, double duration, StepControl control,
          bool coupled = true, std::function<double(double)> ag = groundAcc) {
  contact::Interface iface("AB", 2);
  iface.AddPair("p", o.bN, o.gap, std::make_unique<materials::LinearElasticLaw>(o.kc));
  const auto solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling(iface, *solver);
  const SparseMatrix B = coupled ? iface.B() : SparseMatrix(2, 0);
  auto integ = integrators::makeIntegrator(integrator);
  const integrators::SecondOrderSystem sys{&o.M, &o.C, &o.K};
  TransientAnalysis analysis(sys, {{0, 1, "A"}, {1, 1, "B"}}, {{ag, Vector::Ones(2)}}, B,
                             coupled ? &coupling : nullptr, *integ,
                             {.dt = dt, .duration = duration, .step_control = control});
  Peaks p;
  (void)analysis.Run(p);
  return p;
}

// ---- time step: 1e-6 s to 0.5 s ------------------------------------------------
TEST(Extremes, TinyStepMatchesTheExactFreeMotion) {
  // 1e-6 s over the first 0.02 s (20000 steps, no contact before 0.374 s): the
  // truncation error (omega dt)^2 / 12 ~ 3e-11 is negligible; what remains is
  // round-off, amplified by the difference quotients (u_{n+1} - u_n) / dt^2 of the
  // schemes: eps / (omega dt)^2 ~ 2.2e-16 / 4e-10 ~ 6e-7 relative at most (measured
  // 2e-8 for Newmark, 1e-12 for Houbolt). 1e-6 allowed: tiny steps lose nothing
  // beyond round-off.
  const Oscillators o;
  const double T = 0.02;
  const auto exact = o.exact(T);
  for (const std::string integ : {"houbolt", "newmark"}) {
    const Peaks p = run(o, integ, 1e-6, T, StepControl::kAccept);
    ASSERT_TRUE(p.finite);
    EXPECT_NEAR(p.uA, exact.peak_abs_u(0), 1e-6 * exact.peak_abs_u(0)) << integ;
    EXPECT_NEAR(p.uB, exact.peak_abs_u(1), 1e-6 * exact.peak_abs_u(1)) << integ;
  }
}

TEST(Extremes, HugeStepStaysBounded) {
  // dt = 0.5 s is longer than both periods (0.31 s, 0.44 s) and the excitation's
  // (0.5 s): the unconditionally stable schemes must stay bounded (Newmark: no
  // growth; Houbolt: damped), within the exact peaks' scale.
  const Oscillators o;
  const auto exact = o.exact();
  const double scale = std::max(exact.peak_abs_u(0), exact.peak_abs_u(1));
  for (const std::string integ : {"houbolt", "newmark"})
    for (auto control : {StepControl::kAccept, StepControl::kLocate}) {
      const Peaks p = run(o, integ, 0.5, 5.0, control);
      ASSERT_TRUE(p.finite) << integ;
      EXPECT_LT(std::max(p.uA, p.uB), 2.0 * scale) << integ;
      EXPECT_GE(p.minN, 0.0);  // never a tensile contact force
    }
}

// ---- contact stiffness 1e2 ... 1e12 kN/m --------------------------------------
TEST(Extremes, ContactStiffnessFromSoftToRigidNeverBlowsUp) {
  const Oscillators base;
  const Peaks free = run(base, "newmark", 1e-4, 5.0, StepControl::kAccept, false);
  for (double kc : {1e2, 1e4, 1e6, 1e8, 1e10, 1e12}) {
    Oscillators o = base;
    o.kc = kc;
    const Peaks p = run(o, "newmark", 2e-4, 5.0, StepControl::kLocate);
    ASSERT_TRUE(p.finite) << kc;
    // Pounding only ever redistributes the motion: bounded by a few times the
    // free peaks (it at most transfers the heavier building's momentum).
    EXPECT_LT(p.uA, 3.0 * std::max(free.uA, free.uB)) << kc;
    EXPECT_LT(p.uB, 3.0 * std::max(free.uA, free.uB)) << kc;
    EXPECT_GE(p.minN, 0.0) << kc;
  }
}

TEST(Extremes, StiffContactApproachesTheRigidImpact) {
  // Undamped (variant U): as kc grows the exact solution converges to the rigid
  // impact with restitution 1; the located runs must follow it.
  Oscillators o(100, 300, 40000, 60000, false);
  o.kc = 1e10;
  const auto e10 = o.exact();
  o.kc = 1e12;
  const auto e12 = o.exact();
  // The limit itself: 1e10 -> 1e12 changes the peaks by O(sqrt(m/kc) omega) ~ 1e-3.
  EXPECT_NEAR(e12.peak_abs_u(0), e10.peak_abs_u(0), 5e-3 * e12.peak_abs_u(0));
  EXPECT_NEAR(e12.peak_abs_u(1), e10.peak_abs_u(1), 5e-3 * e12.peak_abs_u(1));
  const Peaks p = run(o, "newmark", 1e-4, 5.0, StepControl::kLocate);
  ASSERT_TRUE(p.finite);
  EXPECT_NEAR(p.uA, e12.peak_abs_u(0), 2e-2 * e12.peak_abs_u(0));
  EXPECT_NEAR(p.uB, e12.peak_abs_u(1), 2e-2 * e12.peak_abs_u(1));
}

// ---- gaps ----------------------------------------------------------------------
TEST(Extremes, ZeroGapAndPreCompressedPairFollowTheExactSolution) {
  for (double gap : {0.0, -0.001}) {
    Oscillators o;
    o.gap = gap;
    const auto exact = o.exact();
    const Peaks p = run(o, "newmark", 1e-4, 5.0, StepControl::kLocate);
    ASSERT_TRUE(p.finite) << gap;
    // Newmark located at 1e-4 s: 2nd-order error ~1e-4 relative on the peaks (the
    // accuracy table of docs/benchmarks.md), 1e-3 allowed.
    EXPECT_NEAR(p.uA, exact.peak_abs_u(0), 1e-3 * exact.peak_abs_u(0)) << gap;
    EXPECT_NEAR(p.uB, exact.peak_abs_u(1), 1e-3 * exact.peak_abs_u(1)) << gap;
    EXPECT_NEAR(p.N, exact.peak_force[0], 2e-3 * exact.peak_force[0]) << gap;
    if (gap < 0) {
      EXPECT_GT(p.N, o.kc * -gap * 0.5);  // the preload acts from the start
    }
  }
}

TEST(Extremes, HugeGapGivesTheUncoupledRunToRoundOff) {
  Oscillators o;
  o.gap = 1.0;  // 1 m: never closes
  for (const std::string integ : {"houbolt", "newmark", "generalized-alpha"}) {
    const Peaks c = run(o, integ, 1e-3, 5.0, StepControl::kLocate, true);
    const Peaks u = run(o, integ, 1e-3, 5.0, StepControl::kLocate, false);
    EXPECT_EQ(c.N, 0.0);
    // r = 0 exactly, so u = u_hat with the same operations: identical bits.
    EXPECT_EQ(c.uA, u.uA) << integ;
    EXPECT_EQ(c.uB, u.uB) << integ;
  }
}

// Pairs touching at rest with friction (the paper's scene: gap 0, f = 0.4) under
// event location. At t = 0 both pairs sit exactly on d = 0, so the first event of
// every pair is at the very start of a step, and while the ground motion is still
// tiny their status flips with round-off. The analysis must neither chatter
// (more than max_events_per_step events in a step: DivergenceError) nor probe
// degenerate sub-steps (Houbolt's cubic through coincident times: NumericalError),
// which both happened before trial steps were bounded below by the shortest
// sub-step; it must locate the real impacts and agree with fine fixed steps.
TEST(Extremes, PaperSceneTouchingAtRestIsLocatedWithoutChatter) {
  const std::string file = std::string(ABUT_SOURCE_DIR) + "/scenes/liolios-two-buildings.json";
  const auto located = [&](double band) {
    return RunScene(ReadSceneFile(file, {{"/analysis/step_control", "locate"}, {"/analysis/event_dead_band", band}}));
  };
  const SceneResult every = located(0.0);  // every status change located
  const SceneResult loc = located(1e-9);   // the default dead band
  EXPECT_GT(loc.stats.substeps, 50);       // the impacts and crushing kinks are located
  // The dead band only drops splits at changes within 1e-9 m of a boundary.
  EXPECT_LE(loc.stats.substeps, every.stats.substeps);
  const SceneResult fixed = RunScene(ReadSceneFile(file));
  const SceneResult fine = RunScene(ReadSceneFile(file, {{"/analysis/dt", 1.25e-4}}));
  for (const char* s : {"A", "B"}) {
    for (const auto pick : {&StructureResult::Hx, &StructureResult::Mz}) {
      const double ref = (fine.structure(s).*pick).peak;
      // Houbolt at 1 ms is within ~1 % of converged on these peaks (docs/benchmarks.md,
      // paper-scene grid); 2 % allowed, for located and fixed steps alike.
      EXPECT_NEAR((loc.structure(s).*pick).peak, ref, 2e-2 * ref) << s;
      EXPECT_NEAR((fixed.structure(s).*pick).peak, ref, 2e-2 * ref) << s;
      // Splitting at every round-off flip changes the event sequence (measured
      // 0.2 %), but stays within the step error of the fixed-step run: 1 %.
      EXPECT_NEAR((loc.structure(s).*pick).peak, (every.structure(s).*pick).peak, 1e-2 * ref) << s;
    }
  }
}

// ---- friction f = 0 and f = 10 on a 2D pair --------------------------------------
// Two 2-DOF masses (x, y); pair normal x, tangent y; ground along (1, 0.7), gap 0.
struct FrictionRecorder final : Recorder {
  double max_T = 0, first_zT = 0, max_slip_change = 0, max_force = 0;
  bool in_first = false, first_done = false;
  double kt = 1.0;
  void Record(const StepSample& s) override {
    const double N = (*s.r)(0), T = (*s.r)(1), zT = (*s.z)(1);
    max_T = std::max(max_T, std::abs(T));
    max_force = std::max(max_force, N);
    if (N > 0 && !first_done) {
      if (!in_first) first_zT = zT - T / kt, in_first = true;
      // Full stick: the slip s = z_T - T / k_t stays at its first-contact value.
      max_slip_change = std::max(max_slip_change, std::abs(zT - T / kt - first_zT));
    } else if (in_first) {
      first_done = true;
    }
  }
};

FrictionRecorder runFriction(double f) {
  Vector m(4), k(4);
  m << 100, 100, 300, 300;
  k << 40000, 25000, 60000, 90000;
  const SparseMatrix M = Matrix(m.asDiagonal()).sparseView(), K = Matrix(k.asDiagonal()).sparseView();
  const SparseMatrix C = Matrix((1.5 * m).asDiagonal()).sparseView();
  Vector bN = Vector::Zero(4), iota(4);
  Matrix bT = Matrix::Zero(4, 1);
  bN << 1, 0, -1, 0;
  bT(1, 0) = 1, bT(3, 0) = -1;
  iota << 1, 0.7, 1, 0.7;
  const double kt = 1e6;
  materials::CoulombFriction::Options fo;
  fo.f = f;
  fo.k_t = kt;
  contact::Interface iface("AB", 4);
  iface.AddPair("p", bN, bT, 0.0, std::make_unique<materials::LinearElasticLaw>(1e6),
                std::make_unique<materials::CoulombFriction>(fo));
  const auto solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling(iface, *solver);
  const SparseMatrix B = iface.B();
  auto integ = integrators::makeIntegrator("newmark");
  const integrators::SecondOrderSystem sys{&M, &C, &K};
  TransientAnalysis analysis(sys, {{0, 2, "A"}, {2, 2, "B"}}, {{groundAcc, iota}}, B, &coupling, *integ,
                             {.dt = 2e-4, .duration = 2.0, .step_control = StepControl::kAccept});
  FrictionRecorder rec;
  rec.kt = kt;
  (void)analysis.Run(rec);
  return rec;
}

TEST(Extremes, FrictionlessPairCarriesNoTangentialForce) {
  const FrictionRecorder r = runFriction(0.0);
  EXPECT_GT(r.max_force, 1.0);  // there is pounding [kN]
  EXPECT_EQ(r.max_T, 0.0);      // and not the slightest tangential force
}

TEST(Extremes, HighFrictionSticksFully) {
  const FrictionRecorder r = runFriction(10.0);
  EXPECT_GT(r.max_force, 1.0);
  EXPECT_GT(r.max_T, 1e-3);  // the stick force is there
  // The tangential relative displacement moves only by the elastic stick T / k_t:
  // the slip is constant to round-off of z (|z| ~ 1e-2 m: 1e-15 m; 1e-12 allowed).
  EXPECT_LT(r.max_slip_change, 1e-12);
}

// ---- P-Delta 0 ... 99 % of the buckling load -------------------------------------
// A cantilever column (0.4 x 0.4, 4 m) under a rigid top slab: the string P-Delta
// stiffness -P/h makes the lateral stiffness k (1 - P/P_cr) (P_cr = k h), so the
// static (and low-frequency) response grows as 1 / (1 - P/P_cr).
struct Column {
  Domain d;
  ElementId col;
  explicit Column(double P) {
    const StructureId s = d.AddStructure("column");
    const NodeId base = d.AddNode(s, {0, 0, 0});
    d.FixAll(base);
    const NodeId top = d.AddNode(s, {0, 0, 4});
    col = d.Emplace<elements::FrameElement>(base, top, materials::rectangularSection(0.4, 0.4, 3e7, 1.25e7),
                                            Vec3::UnitX());
    d.AddRigidSlab(s, {0, 0, 4}, {top}, 50.0, 500.0);
    d.SetAxialForce(col, -P);
  }
};

TEST(Extremes, PDeltaAmplifiesAsOneOverOneMinusPOverPcrAndFailsClearlyAtBuckling) {
  double Pcr = 0.0, k0 = 0.0;
  {
    Column c(100.0);
    AssemblyOptions o;
    o.compute_critical_load_factor = true;
    const ReducedModel m = assemble(c.d, o);
    Pcr = 100.0 * m.structures[0].critical_load_factor;
    Column c0(0.0);
    k0 = Matrix(assemble(c0.d).effectiveStiffness())(0, 0);
    // String P-Delta: P_cr = k h exactly (round-off of the eigen solve: 1e-9).
    EXPECT_NEAR(Pcr, k0 * 4.0, 1e-9 * Pcr);
  }
  for (double ratio : {0.0, 0.5, 0.9, 0.99}) {
    Column c(ratio * Pcr);
    const ReducedModel m = assemble(c.d);
    const double k = Matrix(m.effectiveStiffness())(0, 0);
    // Static response to a lateral force: u(P) / u(0) = k0 / k.
    EXPECT_NEAR(k0 / k, 1.0 / (1.0 - ratio), 1e-8 / (1.0 - ratio)) << ratio;
  }
  for (double ratio : {1.0 + 1e-9, 1.2}) {
    Column c(ratio * Pcr);
    try {
      (void)assemble(c.d);
      ADD_FAILURE() << "no error at P = " << ratio << " P_cr";
    } catch (const LossOfDefinitenessError& e) {
      EXPECT_EQ(e.structure(), "column");
      EXPECT_NE(std::string(e.what()).find("column"), std::string::npos);
    }
  }
}

// ---- mass ratios 1e-3 ... 1e3 ------------------------------------------------------
TEST(Extremes, MassRatiosFromOneThousandthToOneThousand) {
  for (double ratio : {1e-3, 1e-1, 1e1, 1e3}) {
    // B's mass scaled, its frequency kept (k_B = 200 m_B): only the mass ratio changes.
    const Oscillators o(100, 100 * ratio, 40000, 200 * 100 * ratio);
    const auto exact = o.exact();
    const Peaks p = run(o, "newmark", 1e-4, 5.0, StepControl::kLocate);
    ASSERT_TRUE(p.finite) << ratio;
    EXPECT_GE(p.minN, 0.0);
    // Newmark located at 1e-4: the peaks within 1 % of the exact ones at every ratio.
    EXPECT_NEAR(p.uA, exact.peak_abs_u(0), 1e-2 * exact.peak_abs_u(0)) << ratio;
    EXPECT_NEAR(p.uB, exact.peak_abs_u(1), 1e-2 * exact.peak_abs_u(1)) << ratio;
  }
}

// ---- 10^6 steps: memory flat, energy bounded --------------------------------------
long residentKb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

TEST(Extremes, MillionStepsKeepMemoryFlatAndEnergyConstant) {
  // Undamped SDOF, Newmark average acceleration: after the ground motion has
  // decayed (t > 20 s: e^{-40} u0) the energy is conserved by the scheme exactly,
  // so it must stay constant to round-off over the remaining steps.
  // Under sanitizers: 1e5 steps of 1 ms, the same 100 s (the energy window must
  // start after the ground motion has decayed).
  const long steps = kSanitized ? 100000 : 1000000;
  const double dt = kSanitized ? 1e-3 : 1e-4;
  const SparseMatrix M = Matrix::Constant(1, 1, 100.0).sparseView(), K = Matrix::Constant(1, 1, 40000.0).sparseView();
  const SparseMatrix C(1, 1), B(1, 0);
  auto integ = integrators::makeIntegrator("newmark");
  const integrators::SecondOrderSystem sys{&M, &C, &K};
  const double T = steps * dt;
  TransientAnalysis analysis(sys, {}, {{groundAcc, Vector::Ones(1)}}, B, nullptr, *integ, {.dt = dt, .duration = T});
  struct Energy final : Recorder {
    double t_from = 0, emin = 1e300, emax = 0, umax = 0;
    void Record(const StepSample& s) override {
      umax = std::max(umax, std::abs((*s.u)(0)));
      if (s.t < t_from) return;
      const double e = 0.5 * 100.0 * (*s.v)(0) * (*s.v)(0) + 0.5 * 40000.0 * (*s.u)(0) * (*s.u)(0);
      emin = std::min(emin, e), emax = std::max(emax, e);
    }
  } energy;
  energy.t_from = 0.2 * T;
  const long before = residentKb();
  (void)analysis.Run(energy);
  const long after = residentKb();
  // ASan's quarantine keeps freed blocks resident by design: the memory check is
  // meaningful only without it.
  if (!kSanitized) {
    EXPECT_LT(after - before, 1024) << "resident memory grew by " << after - before << " kB";
  }
  EXPECT_LT(energy.umax, 1.0);
  ASSERT_GT(energy.emin, 0.0);
  // Exact conservation up to round-off accumulated over ~1e6 steps (~1e-10).
  EXPECT_LT(energy.emax / energy.emin - 1.0, 1e-8);
}

}  // namespace extremes_test
}  // namespace abut
