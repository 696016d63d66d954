#include "contact/lcp_enumeration_solver.hpp"

#include <gtest/gtest.h>

#include "lib/core/errors.hpp"

namespace abut::contact {
namespace lcp_enumeration_solver_test {

// Tolerance of comparisons with hand solutions: the LU solve of an order <= 3
// system with O(1) entries is exact to a few eps.
constexpr double kTight = 1e-14;

TEST(EnumerationSolver, OneByOne) {
  const EnumerationSolver s;
  Matrix M(1, 1);
  M << 2.0;
  // q < 0: v = -q/M = 1.5.
  LcpResult r = s.Solve(M, Vector::Constant(1, -3.0));
  ASSERT_EQ(r.status, LcpStatus::kSolved);
  EXPECT_NEAR(r.v[0], 1.5, kTight);
  EXPECT_EQ(r.active, std::vector<bool>{true});
  // q >= 0: v = 0 (the first basis tried).
  r = s.Solve(M, Vector::Constant(1, 3.0));
  ASSERT_EQ(r.status, LcpStatus::kSolved);
  EXPECT_EQ(r.v[0], 0.0);
  EXPECT_EQ(r.iterations, 1);
  // M = -1, q = -1: w = -v - 1 < 0 for all v >= 0: no solution, and no basis singular.
  M << -1.0;
  EXPECT_EQ(s.Solve(M, Vector::Constant(1, -1.0)).status, LcpStatus::kInfeasible);
  // M = 0, q = -1: the basis {0} is singular; still provably infeasible (w = -1).
  M << 0.0;
  EXPECT_EQ(s.Solve(M, Vector::Constant(1, -1.0)).status, LcpStatus::kInfeasible);
  // M = 0, q = 0: v = 0 solves it.
  EXPECT_EQ(s.Solve(M, Vector::Zero(1)).status, LcpStatus::kSolved);
}

TEST(EnumerationSolver, FindsAllThreeSolutionsOfANonPProblem) {
  // M = [[1, 2], [2, 1]] (minor det = -3 < 0), q = (-1, -1):
  // solutions v = (1, 0), (0, 1), (1/3, 1/3).
  Matrix M(2, 2);
  M << 1, 2, 2, 1;
  const Vector q = Vector::Constant(2, -1.0);
  const LcpEnumeration all = enumerateLcpSolutions(M, q);
  EXPECT_EQ(all.bases_tried, 4);
  EXPECT_EQ(all.singular_bases, 0);
  ASSERT_EQ(all.solutions.size(), 3u);
  EXPECT_NEAR((all.solutions[0] - Vector::Unit(2, 0)).norm(), 0.0, kTight);
  EXPECT_NEAR((all.solutions[1] - Vector::Unit(2, 1)).norm(), 0.0, kTight);
  EXPECT_NEAR((all.solutions[2] - Vector::Constant(2, 1.0 / 3.0)).norm(), 0.0, kTight);
  EXPECT_EQ(all.bases[2], (std::vector<bool>{true, true}));
  // The solver returns the first in subset order.
  const LcpResult r = EnumerationSolver().Solve(M, q);
  ASSERT_TRUE(r.solved());
  EXPECT_NEAR((r.v - Vector::Unit(2, 0)).norm(), 0.0, kTight);
}

TEST(EnumerationSolver, DegenerateSolutionIsListedOnce) {
  // M = I, q = (0, -1): v = (0, 1); the bases {1} and {0,1} both give it.
  const LcpEnumeration all = enumerateLcpSolutions(Matrix::Identity(2, 2), (Vector(2) << 0.0, -1.0).finished());
  ASSERT_EQ(all.solutions.size(), 1u);
  EXPECT_EQ(all.solutions[0], (Vector(2) << 0.0, 1.0).finished());
}

TEST(EnumerationSolver, SizeLimit) {
  EnumerationSolver::Options o;
  o.max_size = 3;
  const EnumerationSolver s(o);
  EXPECT_EQ(s.Solve(Matrix::Identity(4, 4), -Vector::Ones(4)).status, LcpStatus::kTooLarge);
  EXPECT_EQ(s.Solve(Matrix::Identity(3, 3), -Vector::Ones(3)).status, LcpStatus::kSolved);
  EXPECT_THROW((void)enumerateLcpSolutions(Matrix::Identity(4, 4), -Vector::Ones(4), o), InputError);
  o.max_size = 0;
  EXPECT_THROW(EnumerationSolver{o}, InputError);
  o.max_size = 16;
  o.tolerance = 0.0;
  EXPECT_THROW(EnumerationSolver{o}, InputError);
}

TEST(EnumerationSolver, SingularButFeasibleIsUndecidedNotInfeasible) {
  // M = [[0, 1], [0, 0]], q = (-1, 0): w = (v2 - 1, 0), so the solutions are
  // v = (0, t) with t >= 1 and v = (t, 1) with t >= 0. Their supports {1} and {0,1}
  // have singular principal submatrices (M(1,1) = 0, det = 0): enumeration sees no
  // basic solution, but the problem is solvable, so it may not say "infeasible".
  Matrix M(2, 2);
  M << 0, 1, 0, 0;
  const Vector q = (Vector(2) << -1.0, 0.0).finished();
  EXPECT_EQ(EnumerationSolver().Solve(M, q).status, LcpStatus::kSingularPivot);
}

}  // namespace lcp_enumeration_solver_test
}  // namespace abut::contact
