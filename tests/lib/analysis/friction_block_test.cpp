// A block on a moving support with Coulomb friction, through the whole
// transient analysis (interface, contact problem, event location): the support
// accelerates with a0 = 2 f g for t < t1, then moves uniformly. Relative to the
// support the block slips with u'' = -(a0 - f g) = -f g, then after t1 decelerates
// with u'' = +f g until it sticks at t_s = 2 t1, and stays at u = -f g t1^2:
// a stick-slip history with a closed-form solution (rigid-plastic friction).
//
// With an elastic stick (stiffness k_T, omega = sqrt(k_T / m)) the block is first
// held by the spring: z'' = -a0 - omega^2 z until the spring force reaches f p, at
// omega t = theta, cos theta = 1 - f g / a0. By then it moves faster than the
// rigid-plastic block: dv = (a0 / omega)(sin theta - theta f g / a0). After the
// onset both slide with the same accelerations, so dv stays until the stop, which
// comes dv / (f g) later: u_end = -f g t1^2 - 2 t1 dv - dv^2 / (2 f g), up to
// O(a0 / omega^2) (the spring's deflections). For k_T = 1e7: 0.27 % beyond the
// rigid-plastic value (this was the unexplained residual of earlier versions).
#include <gtest/gtest.h>

#include <cmath>

#include "contact/lcp_solver_registry.hpp"
#include "integrators/integrator_registry.hpp"
#include "lib/analysis/contact_coupling.hpp"
#include "lib/analysis/transient_analysis.hpp"
#include "lib/recorders/envelope_recorder.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "materials/tangential_law_coulomb_friction.hpp"

namespace abut {
namespace friction_block_test {

constexpr double kG = 9.81, kMass = 10.0, kF = 0.3, kStiff = 1e7, kT1 = 0.5;

struct BlockRun {
  double u_end = 0.0;          // relative displacement at the end [m]
  double max_ratio = 0.0;      // max |q| / (f p) over the run
  double slip_ratio_min = 2.0; // min |q| / (f p) while slipping
  double stick_time = -1.0;    // first time the pair sticks after t1
  double max_q_open = 0.0;
};

struct Probe final : Recorder {
  BlockRun& out;
  explicit Probe(BlockRun& o) : out(o) {}
  void Record(const StepSample& s) override {
    if (!s.r || s.r->size() < 2) return;
    const double p = (*s.r)(0), q = (*s.r)(1);
    if (p > 0.0) {
      const double ratio = std::abs(q) / (kF * p);
      out.max_ratio = std::max(out.max_ratio, ratio);
      if (s.t > 0.05 && s.t < 2 * kT1 - 0.05) out.slip_ratio_min = std::min(out.slip_ratio_min, ratio);
    } else {
      out.max_q_open = std::max(out.max_q_open, std::abs(q));
    }
    const bool stick = s.contact_status && !s.contact_status->empty() &&
                       (*s.contact_status)[0].tangential == contact::TangentialState::kStick;
    if (out.stick_time < 0 && s.t > kT1 && stick) out.stick_time = s.t;
    out.u_end = (*s.u)(0);
  }
};

BlockRun run(double a0, double dt, double f = kF, StepControl control = StepControl::kLocate, double k_t = kStiff) {
  Matrix Md = Matrix::Zero(2, 2);
  Md.diagonal() << kMass, kMass;
  const SparseMatrix M = Md.sparseView(), C(2, 2), K(2, 2);  // the block is held by the contact only
  contact::Interface iface("support", 2);
  Vector bN(2);
  bN << 0.0, -1.0;  // the block moving down (-y) presses on the support
  Matrix bT(2, 1);
  bT << 1.0, 0.0;
  materials::CoulombFriction::Options fo;
  fo.f = f;
  fo.k_t = k_t;
  // Pre-compressed by the weight: at u = 0 the pair carries m g (static equilibrium).
  iface.AddPair("base", bN, bT, -kMass * kG / kStiff, std::make_unique<materials::LinearElasticLaw>(kStiff),
                std::make_unique<materials::CoulombFriction>(fo));
  const auto solver = contact::makeLcpSolver("lemke");
  ContactCoupling coupling(iface, *solver);
  const SparseMatrix B = iface.B();
  auto integ = integrators::makeIntegrator("newmark");
  Vector ix(2), iy(2);
  ix << 1.0, 0.0;
  iy << 0.0, 1.0;
  TransientAnalysis analysis({&M, &C, &K}, {{0, 2, "block"}},
                             {{[a0](double t) { return t < kT1 ? a0 : 0.0; }, ix}, {[](double) { return kG; }, iy}},
                             B, &coupling, *integ, {.dt = dt, .duration = 1.5, .step_control = control});
  BlockRun out;
  Probe probe(out);
  (void)analysis.Run(probe);
  return out;
}

// The support's acceleration jumps at t1 (a grid point): the trapezoidal average
// of Newmark over the step ending at t1 loses half a step of it, a velocity error
// of a0 dt / 2, so the displacement error of the frictionless block is at most
// a0 dt / 2 * (T - t1), first order in dt.
double jumpBound(double a0, double dt) { return 0.5 * a0 * dt * (1.5 - kT1); }

// The elastic-stick closed form above (final position).
double elasticStickEnd(double a0, double k_t) {
  const double w = std::sqrt(k_t / kMass), fg = kF * kG;
  const double theta = std::acos(1.0 - fg / a0);
  const double dv = (a0 / w) * (std::sin(theta) - theta * fg / a0);
  return -fg * kT1 * kT1 - 2.0 * kT1 * dv - dv * dv / (2.0 * fg);
}

TEST(FrictionBlock, StickSlipStickMatchesTheClosedForm) {
  const double a0 = 2.0 * kF * kG;
  const double exact = elasticStickEnd(a0, kStiff);  // -0.73777 m (rigid-plastic -0.73575)
  double last_error = 0.0;
  for (double dt : {1e-3, 5e-4, 2.5e-4}) {
    const BlockRun r = run(a0, dt);
    // The load jump at t1 costs a velocity error a0 dt / 2 (see jumpBound), kept
    // until the stop t1 later: a0 dt t1 / 2 of position, first order in dt; plus
    // the neglected O(a0 / omega^2) = 6e-6 m. Measured with event location: 1.15,
    // 1.08, 1.06 times that (the spring's onset phase, pi / (3 omega) = 1.05 ms,
    // is not resolved at these steps; fixed steps: 0.97 at each).
    const double error = std::abs(r.u_end - exact);
    EXPECT_LE(error, 1.2 * 0.5 * a0 * dt * kT1 + a0 * kMass / kStiff) << "dt " << dt;
    if (last_error > 0.0) {
      EXPECT_NEAR(std::log2(last_error / error), 1.0, 0.1) << "dt " << dt;  // order 1
    }
    last_error = error;
    // It sticks when the relative velocity returns to zero, at t_s = 2 t1, shifted
    // by the velocity error of the load jump (a0 dt / 2 / (f g) = dt) and seen at
    // most two steps later (the stick spring's first oscillation): 3 dt.
    EXPECT_NEAR(r.stick_time, 2 * kT1, 3 * dt) << "dt " << dt;
    // Coulomb: never above the cone (round-off of the LCP), on it while slipping.
    EXPECT_LE(r.max_ratio, 1.0 + 1e-9);
    EXPECT_GT(r.slip_ratio_min, 1.0 - 1e-9);
  }
}

// The shift beyond rigid-plastic friction is the stick spring's: it scales with
// 1 / omega (2.7 % at k_T = 1e5, 0.87 % at 1e6, 0.27 % at 1e7), and the elastic-stick
// closed form follows it within the same bound at every stiffness.
TEST(FrictionBlock, TheShiftBeyondRigidPlasticFrictionIsTheStickSpring) {
  const double a0 = 2.0 * kF * kG, dt = 2.5e-4, rigid = -kF * kG * kT1 * kT1;
  for (const double k_t : {1e5, 1e6, 1e7}) {
    const BlockRun r = run(a0, dt, kF, StepControl::kAccept, k_t);
    const double exact = elasticStickEnd(a0, k_t);
    EXPECT_LE(std::abs(r.u_end - exact), 1.05 * 0.5 * a0 * dt * kT1 + a0 * kMass / k_t) << "k_t " << k_t;
    // Without the spring's term the rigid-plastic value would be off by far more.
    EXPECT_GT(std::abs(r.u_end - rigid), 3.0 * std::abs(r.u_end - exact)) << "k_t " << k_t;
  }
}

TEST(FrictionBlock, BelowTheFrictionLimitTheBlockSticks) {
  const double a0 = 0.5 * kF * kG;
  const BlockRun r = run(a0, 1e-3);
  // Only the elastic stick deformation m a0 / k_T (at most twice it dynamically).
  EXPECT_LE(std::abs(r.u_end), 2.0 * kMass * a0 / kStiff + 1e-12);
  EXPECT_LE(r.max_ratio, 1.0);
}

TEST(FrictionBlock, FrictionlessBlockFollowsTheGroundFreely) {
  const double a0 = 2.0 * kF * kG;
  const BlockRun r = run(a0, 1e-3, 0.0);
  // f = 0: no tangential force at all; u'' = -a0 for t < t1, then uniform motion.
  const double v1 = -a0 * kT1;
  const double exact = -0.5 * a0 * kT1 * kT1 + v1 * (1.5 - kT1);
  EXPECT_NEAR(r.u_end, exact, 1.01 * jumpBound(a0, 1e-3));
  EXPECT_EQ(r.max_ratio, 0.0);
}

}  // namespace friction_block_test
}  // namespace abut
