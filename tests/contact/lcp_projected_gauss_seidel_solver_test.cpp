#include "contact/lcp_projected_gauss_seidel_solver.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"

namespace abut::contact {
namespace lcp_projected_gauss_seidel_solver_test {

// The 1D Laplacian-like SPD matrix tridiag(-1, 2.05, -1): slow for Gauss-Seidel,
// the classic case where over-relaxation pays.
Matrix laplacian(int n) {
  Matrix M = 2.05 * Matrix::Identity(n, n);
  for (int i = 0; i + 1 < n; ++i) M(i, i + 1) = M(i + 1, i) = -1.0;
  return M;
}

TEST(ProjectedGaussSeidelSolver, OverRelaxationNeedsFewerSweeps) {
  const int n = 30;
  const Matrix M = laplacian(n);
  Vector q = -Vector::Ones(n);
  q.tail(10).setConstant(0.5);  // some components inactive
  ProjectedGaussSeidelSolver::Options gs, sor;
  sor.relaxation = 1.7;
  const LcpResult a = ProjectedGaussSeidelSolver(gs).Solve(M, q);
  const LcpResult b = ProjectedGaussSeidelSolver(sor).Solve(M, q);
  ASSERT_TRUE(a.solved());
  ASSERT_TRUE(b.solved());
  EXPECT_LT(b.iterations * 2, a.iterations) << a.iterations << " vs " << b.iterations;
}

TEST(ProjectedGaussSeidelSolver, WarmStartFromTheActiveSetIsImmediate) {
  const Matrix M = laplacian(20);
  const Vector q = -Vector::LinSpaced(20, -1.0, 1.0);
  const ProjectedGaussSeidelSolver s;
  const LcpResult cold = s.Solve(M, q);
  ASSERT_TRUE(cold.solved());
  const LcpResult warm = s.Solve(M, q, cold.active);
  ASSERT_TRUE(warm.solved());
  EXPECT_EQ(warm.iterations, 0);
}

TEST(ProjectedGaussSeidelSolver, StatusesWhenItCannotWork) {
  // A non-positive diagonal entry: M is not P and the sweep is undefined.
  Matrix M = Matrix::Identity(2, 2);
  M(1, 1) = 0.0;
  EXPECT_EQ(ProjectedGaussSeidelSolver().Solve(M, -Vector::Ones(2)).status, LcpStatus::kNotPMatrix);
  // Sweep limit.
  ProjectedGaussSeidelSolver::Options o;
  o.max_sweeps = 3;
  const LcpResult r = ProjectedGaussSeidelSolver(o).Solve(laplacian(30), -Vector::Ones(30));
  EXPECT_EQ(r.status, LcpStatus::kNoConvergence);
  EXPECT_EQ(r.iterations, 3);
  // Murty's cyclic P-matrix [[1,2,0],[0,1,2],[2,0,1]] with q = -1 (solution
  // (1,1,1)/3) is neither symmetric nor an H-matrix: from v = 0 the sweeps rotate
  // through (1,1,0), (0,1,1), (1,0,1), ... forever (period 3, worked by hand).
  Matrix C(3, 3);
  C << 1, 2, 0, 0, 1, 2, 2, 0, 1;
  o.max_sweeps = 300;
  const LcpResult c = ProjectedGaussSeidelSolver(o).Solve(C, -Vector::Ones(3));
  EXPECT_EQ(c.status, LcpStatus::kNoConvergence);
  EXPECT_EQ(c.iterations, 300);
  EXPECT_EQ(c.residual, 1.0);
}

TEST(ProjectedGaussSeidelSolver, OptionsAreChecked) {
  ProjectedGaussSeidelSolver::Options o;
  o.relaxation = 2.0;
  EXPECT_THROW(ProjectedGaussSeidelSolver{o}, InputError);
  o.relaxation = 0.0;
  EXPECT_THROW(ProjectedGaussSeidelSolver{o}, InputError);
  o = {};
  o.max_sweeps = 0;
  EXPECT_THROW(ProjectedGaussSeidelSolver{o}, InputError);
}

}  // namespace lcp_projected_gauss_seidel_solver_test
}  // namespace abut::contact
