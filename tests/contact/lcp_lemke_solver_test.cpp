#include "contact/lcp_lemke_solver.hpp"

#include <gtest/gtest.h>

#include "contact/lcp_enumeration_solver.hpp"
#include "lib/core/errors.hpp"

namespace abut::contact {
namespace lcp_lemke_solver_test {

TEST(LemkeSolver, ZeroPivotsWhenQIsNonnegative) {
  const LcpResult r = LemkeSolver().Solve(Matrix::Identity(3, 3), (Vector(3) << 0, 1, 2).finished());
  EXPECT_EQ(r.status, LcpStatus::kSolved);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.v, Vector::Zero(3));
}

TEST(LemkeSolver, LexicographicRuleAvoidsCyclingUnderDegeneracy) {
  // Degenerate (q_3 = 0, tied ratios): with ties given to the first row, Lemke
  // cycles here (found by a search over small integer problems); the lexicographic
  // rule solves it in 3 pivots. enumeration confirms a solution exists.
  Matrix M(3, 3);
  M << 0, 2, 2, 1, 2, -1, -2, -2, 2;
  const Vector q = (Vector(3) << -2, -2, 0).finished();
  const LcpResult lex = LemkeSolver().Solve(M, q);
  EXPECT_EQ(lex.status, LcpStatus::kSolved);
  EXPECT_EQ(lex.iterations, 3);
  LemkeSolver::Options o;
  o.lexicographic = false;
  o.max_pivots = 200;
  const LcpResult first_row = LemkeSolver(o).Solve(M, q);
  EXPECT_EQ(first_row.status, LcpStatus::kNoConvergence);
  EXPECT_EQ(first_row.iterations, 200);
  EXPECT_TRUE(EnumerationSolver().Solve(M, q).solved());
}

TEST(LemkeSolver, RayTerminationOnAnInfeasibleProblem) {
  // w = -v - 1: no solution; the first pivot brings z0 in, then v enters with a
  // column that has no positive entry.
  const LcpResult r = LemkeSolver().Solve(Matrix::Constant(1, 1, -1.0), Vector::Constant(1, -1.0));
  EXPECT_EQ(r.status, LcpStatus::kRayTermination);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_TRUE(isProvenInfeasible(Matrix::Constant(1, 1, -1.0), Vector::Constant(1, -1.0)));
}

TEST(LemkeSolver, FeasibilityCertificate) {
  // M = [[1, 2], [2, 1]] (not P): LCP(M, -1) has three solutions, so it is feasible;
  // M = [[0, 1], [0, 0]], q = (-1, -1): w_2 = -1 always, infeasible.
  Matrix M(2, 2);
  M << 1, 2, 2, 1;
  EXPECT_FALSE(isProvenInfeasible(M, -Vector::Ones(2)));
  EXPECT_FALSE(isProvenInfeasible(M, Vector::Ones(2)));
  Matrix N(2, 2);
  N << 0, 1, 0, 0;
  EXPECT_TRUE(isProvenInfeasible(N, -Vector::Ones(2)));
}

TEST(LemkeSolver, OptionsAreChecked) {
  LemkeSolver::Options o;
  o.max_pivots = 0;
  EXPECT_THROW(LemkeSolver{o}, InputError);
  o = {};
  o.tolerance = -1;
  EXPECT_THROW(LemkeSolver{o}, InputError);
  o = {};
  o.pivot_tolerance = 0.5;
  EXPECT_THROW(LemkeSolver{o}, InputError);
}

TEST(LemkeSolver, PivotLimitReportsNoConvergence) {
  // lcp_exp_murty2.dat: M upper triangular, 1 on the diagonal, 2 above (its text
  // lines are the columns);
  // q = -(126, 124, 120, 112, 96, 64). Lemke needs 2^6 = 64 pivots (Murty 1988, ch. 6).
  Matrix M = Matrix::Identity(6, 6);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < j; ++i) M(i, j) = 2.0;
  const Vector q = -(Vector(6) << 126, 124, 120, 112, 96, 64).finished();
  EXPECT_EQ(LemkeSolver().Solve(M, q).iterations, 64);
  LemkeSolver::Options o;
  o.max_pivots = 10;
  const LcpResult r = LemkeSolver(o).Solve(M, q);
  EXPECT_EQ(r.status, LcpStatus::kNoConvergence);
  EXPECT_EQ(r.iterations, 10);
}

}  // namespace lcp_lemke_solver_test
}  // namespace abut::contact
