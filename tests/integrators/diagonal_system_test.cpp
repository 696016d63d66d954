// Lumped M and mass-proportional C take a fused loop in the schemes' effective
// load (TransientIntegrator::diagonalMass / diagonalDamping): every scheme must
// step bit for bit as through the sparse products, which an explicitly stored zero
// off the diagonal (a pattern the fast path does not take) forces.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <string>
#include <vector>

#include "integrators/integrator_registry.hpp"

namespace abut::integrators {
namespace diagonal_system_test {

// Diagonal M and C (3 DOFs), coupled K; with `stored_zero` M and C also store an
// exact zero at (0, 1).
SparseMatrix Diagonal(const std::vector<double>& d, bool stored_zero) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < static_cast<int>(d.size()); ++i) t.emplace_back(i, i, d[static_cast<std::size_t>(i)]);
  if (stored_zero) t.emplace_back(0, 1, 0.0);
  SparseMatrix A(static_cast<int>(d.size()), static_cast<int>(d.size()));
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// 200 steps under a harmonic load, dt changing every 50 steps: the final state.
std::vector<Vector> Steps(const std::string& scheme, bool stored_zero, bool damped) {
  const SparseMatrix M = Diagonal({2.0, 3.0, 1.5}, stored_zero);
  const SparseMatrix C = damped ? Diagonal({0.4, 0.9, 0.3}, stored_zero) : SparseMatrix(3, 3);
  Matrix Kd(3, 3);
  Kd << 900, -400, 0, -400, 700, -300, 0, -300, 300;
  const SparseMatrix K = Kd.sparseView();
  auto integ = makeIntegrator(scheme);
  const SecondOrderSystem sys{&M, &C, &K};
  const auto load = [](double t) {
    Vector f(3);
    f << std::sin(7 * t), 0.5 * std::cos(5 * t), -0.2;
    return f;
  };
  Vector u0(3), v0(3);
  u0 << 0.01, -0.02, 0.005;
  v0 << 0.1, 0.0, -0.05;
  integ->Start(sys, 0.0, u0, v0, load(0.0));
  double t = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double dt = 0.002 * (1 + k / 50);
    const auto [a0, a1] = integ->coefficients(dt);
    const Matrix Khat = a0 * Matrix(M) + a1 * Matrix(C) + Kd;
    const Vector f = load(t + dt);
    const Vector u = Khat.llt().solve(integ->effectiveLoad(dt, f));
    integ->Commit(dt, u, f);
    t += dt;
  }
  const auto& s = integ->state();
  return {s.u, s.v, s.a};
}

TEST(DiagonalSystem, EverySchemeStepsAsThroughTheSparseProducts) {
  for (const std::string& scheme : integratorNames())
    for (bool damped : {false, true}) {
      const auto fast = Steps(scheme, false, damped), sparse = Steps(scheme, true, damped);
      for (std::size_t k = 0; k < fast.size(); ++k)
        for (int i = 0; i < 3; ++i) EXPECT_EQ(fast[k][i], sparse[k][i]) << scheme << " damped " << damped << " state " << k;
      EXPECT_GT(fast[0].norm(), 0.0);
    }
}

}  // namespace diagonal_system_test
}  // namespace abut::integrators
