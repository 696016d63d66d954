#include "lib/studies/exact_pounding_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>

#include "lib/core/errors.hpp"
#include "tests/support/two_oscillators.hpp"

namespace abut {
namespace exact_pounding_solver_test {

// tests/support/two_oscillators.hpp as dense matrices, variant U (no damping) by
// default, or D (C set by the test).
struct TwoOscillators {
  testing::TwoOscillators o{false};
  Matrix M = o.Md, K = o.Kd, C = o.Cd;
  Vector iota = o.iota;
  GapSpring spring(double gap, double kc) const { return {o.bN, gap, kc}; }
};

const auto groundAcc = testing::paperGroundAcc;

// Classical RK4 on x' = f(t, x) with the same gap springs: an independent solution.
Vector rk4(const TwoOscillators& s, const std::vector<GapSpring>& springs, double T, double h) {
  const Matrix Minv = s.M.inverse();
  auto f = [&](double t, const Vector& x) {
    Vector u = x.head(2), v = x.tail(2);
    Vector force = -s.K * u - s.C * v - s.M * s.iota * groundAcc(t);
    for (const auto& sp : springs) force -= sp.b * sp.k * std::max(0.0, sp.b.dot(u) - sp.gap);
    Vector dx(4);
    dx << v, Minv * force;
    return dx;
  };
  Vector x = Vector::Zero(4);
  const int steps = static_cast<int>(std::round(T / h));
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    const Vector k1 = f(t, x), k2 = f(t + h / 2, x + h / 2 * k1), k3 = f(t + h / 2, x + h / 2 * k2),
                 k4 = f(t + h, x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

TEST(ExactPounding, FreeVibrationPeaksMatchTheSceneNotes) {
  const TwoOscillators s;
  const auto solver = ExactPoundingSolver::decayingSine(s.M, s.C, s.K, s.iota, {});
  const auto r = solver.Solve({});
  // The scene notes quote 7.66 mm and 23.44 mm (rounded to 0.01 mm).
  EXPECT_NEAR(r.peak_abs_u(0) * 1e3, 7.66, 0.005);
  EXPECT_NEAR(r.peak_abs_u(1) * 1e3, 23.44, 0.005);
}

TEST(ExactPounding, FirstImpactAtTheQuotedTime) {
  const TwoOscillators s;
  const auto solver = ExactPoundingSolver::decayingSine(s.M, s.C, s.K, s.iota, {s.spring(0.005, 1e6)});
  const auto r = solver.Solve({});
  ASSERT_FALSE(r.events.empty());
  EXPECT_TRUE(r.events.front().closing);
  EXPECT_NEAR(r.events.front().t, 0.374, 0.0005);  // quoted to 1 ms
  EXPECT_GT(r.impacts[0], 1);
  EXPECT_GT(r.peak_force[0], 0.0);
}

TEST(ExactPounding, AgreesWithFineRungeKuttaThroughImpacts) {
  TwoOscillators s;
  s.C = 2.0 * 0.05 * Vector((Vector(2) << 20.0 * 100.0, 14.142 * 300.0).finished()).asDiagonal();
  const std::vector<GapSpring> springs{s.spring(0.005, 1e6)};
  const auto solver = ExactPoundingSolver::decayingSine(s.M, s.C, s.K, s.iota, springs);
  const double T = 1.0;
  const auto states = solver.statesAt({T}, ExactPoundingOptions{.duration = T});
  ASSERT_EQ(states.size(), 1u);
  // RK4 across the force kink converges at second order; the two step sizes bound its error.
  const Vector x1 = rk4(s, springs, T, 2e-5), x2 = rk4(s, springs, T, 1e-5);
  const double rk_err = (x1 - x2).norm();
  EXPECT_LT((states[0] - x2).norm(), 4.0 * rk_err + 1e-12 * x2.norm());
  EXPECT_LT(rk_err, 1e-6 * x2.norm());
}

TEST(ExactPounding, StiffContactApproachesElasticRigidImpact) {
  // Variant U, no damping: as kc grows the contact time per impact shrinks like 1/sqrt(kc).
  const TwoOscillators s;
  double previous = 1e9;
  for (double kc : {1e6, 1e8, 1e10}) {
    const auto r = ExactPoundingSolver::decayingSine(s.M, s.C, s.K, s.iota, {s.spring(0.005, kc)}).Solve({});
    const double per_impact = r.contact_time[0] / r.impacts[0];
    EXPECT_LT(per_impact, previous);
    previous = per_impact;
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(ExactPounding, RejectsBadInput) {
  const TwoOscillators s;
  GapSpring bad = s.spring(0.005, -1.0);
  EXPECT_THROW(ExactPoundingSolver::decayingSine(s.M, s.C, s.K, s.iota, {bad}), InputError);
}

}  // namespace exact_pounding_solver_test
}  // namespace abut
