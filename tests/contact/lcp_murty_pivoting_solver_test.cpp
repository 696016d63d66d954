#include "contact/lcp_murty_pivoting_solver.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"

namespace abut::contact {
namespace lcp_murty_pivoting_solver_test {

TEST(MurtyPivotingSolver, DetectsANonPMatrixByANonPositivePivot) {
  // M = [[1, 2], [2, 1]], q = (-1, -3): the least index 0 pivots first (T_00 = 1),
  // then t_1 = -3 + 2 = -1 < 0 asks for a pivot on T_11 = 1 - 4 = -3 < 0, the ratio
  // det M / M_00 of principal minors: not P.
  Matrix M(2, 2);
  M << 1, 2, 2, 1;
  const LcpResult r = MurtyPivotingSolver().Solve(M, (Vector(2) << -1.0, -3.0).finished());
  EXPECT_EQ(r.status, LcpStatus::kNotPMatrix);
  // A zero diagonal: a singular pivot at once.
  const LcpResult z = MurtyPivotingSolver().Solve(Matrix::Zero(1, 1), Vector::Constant(1, -1.0));
  EXPECT_EQ(z.status, LcpStatus::kSingularPivot);
  EXPECT_EQ(z.iterations, 1);
}

TEST(MurtyPivotingSolver, WarmStartCostsOnlyTheSetupPivots) {
  // M = I + 1 1^T, q = -1: v = 1/(n+1) everywhere. Cold: the least-index rule;
  // warm from the exact support: n setup pivots and no further ones.
  const int n = 6;
  const Matrix M = Matrix::Identity(n, n) + Matrix::Ones(n, n);
  const LcpResult cold = MurtyPivotingSolver().Solve(M, -Vector::Ones(n));
  ASSERT_TRUE(cold.solved());
  const LcpResult warm = MurtyPivotingSolver().Solve(M, -Vector::Ones(n), cold.active);
  ASSERT_TRUE(warm.solved());
  EXPECT_EQ(warm.iterations, n);
  EXPECT_LE((warm.v - cold.v).lpNorm<Eigen::Infinity>(), 1e-15 * 8);
}

TEST(MurtyPivotingSolver, OptionsAreChecked) {
  MurtyPivotingSolver::Options o;
  o.max_pivots = 0;
  EXPECT_THROW(MurtyPivotingSolver{o}, InputError);
  o = {};
  o.pivot_tolerance = -1;
  EXPECT_THROW(MurtyPivotingSolver{o}, InputError);
}

}  // namespace lcp_murty_pivoting_solver_test
}  // namespace abut::contact
