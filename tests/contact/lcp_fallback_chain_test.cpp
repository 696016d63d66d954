// LcpFallbackChain (contact/lcp_fallback_chain.hpp): an LCP that the configured
// solver fails on but that has a solution gets one, from the first fallback that
// finds it; every answer is validated; the counts name the rescuer.
#include "contact/lcp_fallback_chain.hpp"

#include <gtest/gtest.h>

#include "contact/lcp_solver_registry.hpp"
#include "lib/core/errors.hpp"
#include "lib/io/lcp_file.hpp"

namespace abut::contact {
namespace lcp_fallback_chain_test {

std::string siconos(const char* file) { return std::string(ABUT_SHARED_DIR) + "/lcp-cases/siconos/" + file; }

// The bimatrix game lcp_CPS_3 (n = 4, not P, solvable; README: Lemke fails on it
// with the covering vector of ones, as Siconos' Lemke does).
TEST(LcpFallbackChain, LemkeRayTerminationIsRescuedAndTheAnswerIsASolution) {
  const LcpProblem p = ReadLcpFile(siconos("lcp_CPS_3.dat"));
  const LemkeSolver lemke;
  ASSERT_EQ(lemke.Solve(p.M, p.q).status, LcpStatus::kRayTermination);  // the premise
  const LcpEnumeration all = enumerateLcpSolutions(p.M, p.q);
  ASSERT_FALSE(all.solutions.empty());  // a solution exists

  const LcpFallbackChain chain;
  LcpResult sol;
  LcpFallbackChain::Outcome outcome;
  ASSERT_TRUE(chain.Solve(lemke, p.M, p.q, {}, sol, outcome)) << outcome.attempts;
  EXPECT_EQ(sol.status, LcpStatus::kSolved);
  ASSERT_GE(outcome.rescuer, 1);  // not lemke itself
  EXPECT_NE(outcome.attempts.find("'lemke': ray termination"), std::string::npos) << outcome.attempts;
  // A solution within the rescuer's tolerance 1e-10 (1 + ||q||), recomputed here
  // from the original data, not taken from the solver.
  const double bar = 1e-10 * (1.0 + p.q.lpNorm<Eigen::Infinity>());
  EXPECT_LE(complementarityResidual(p.M, p.q, sol.v), bar);
  EXPECT_GE(sol.v.minCoeff(), 0.0);
  // And one of the enumerated solutions (distinct to 1e-9 relative there).
  bool known = false;
  for (const Vector& v : all.solutions) known = known || (v - sol.v).lpNorm<Eigen::Infinity>() <= 1e-8 * (1.0 + v.lpNorm<Eigen::Infinity>());
  EXPECT_TRUE(known);
}

// The block-diagonal LCP of lcp_CPS_3 (n = 4: Lemke ray-terminates, Murty a
// singular pivot) and lcp_CPS_2 (n = 3: Murty and BPP a singular pivot) is
// solved by none of the pivoting methods (pinned below: the premise), but has
// a solution, the two blocks' solutions stacked: enumeration rescues it. The
// chain skips the configured method and stops at the first success, so the
// outcome names exactly which method solved it.
TEST(LcpFallbackChain, EnumerationRescuesWhenEveryPivotingMethodFails) {
  const LcpProblem a = ReadLcpFile(siconos("lcp_CPS_3.dat"));
  const LcpProblem b = ReadLcpFile(siconos("lcp_CPS_2.dat"));
  const int n = 7;
  Matrix M = Matrix::Zero(n, n);
  M.topLeftCorner(4, 4) = a.M;
  M.bottomRightCorner(3, 3) = b.M;
  Vector q(n);
  q << a.q, b.q;
  ASSERT_EQ(LemkeSolver().Solve(M, q).status, LcpStatus::kRayTermination);
  ASSERT_FALSE(MurtyPivotingSolver().Solve(M, q).solved());
  ASSERT_FALSE(BlockPrincipalPivotingSolver().Solve(M, q).solved());

  const LcpFallbackChain chain;
  LcpResult sol;
  LcpFallbackChain::Outcome outcome;
  ASSERT_TRUE(chain.Solve(LemkeSolver(), M, q, {}, sol, outcome)) << outcome.attempts;
  EXPECT_EQ(outcome.rescuer, 3);
  EXPECT_STREQ(LcpRescueCounts::name(outcome.rescuer), "enum");
  for (const char* part : {"'lemke': ray termination", "'murty': singular pivot", "'bpp': singular pivot"})
    EXPECT_NE(outcome.attempts.find(part), std::string::npos) << outcome.attempts;
  // Each block's part solves that block (recomputed from the data, enumeration's
  // tolerance 1e-10 (1 + ||q||)).
  EXPECT_LE(complementarityResidual(a.M, a.q, sol.v.head(4)), 1e-10 * (1.0 + a.q.lpNorm<Eigen::Infinity>()));
  EXPECT_LE(complementarityResidual(b.M, b.q, sol.v.tail(3)), 1e-10 * (1.0 + b.q.lpNorm<Eigen::Infinity>()));

  // Off: the configured solver's failure stands.
  LcpFallbackChain::Options off;
  off.enabled = false;
  EXPECT_FALSE(LcpFallbackChain(off).Solve(LemkeSolver(), M, q, {}, sol, outcome));
  EXPECT_EQ(outcome.rescuer, -1);
  // Enumeration limit below the order: nothing rescues, and the message says why.
  LcpFallbackChain::Options small;
  small.enumeration_max_order = 6;
  EXPECT_FALSE(LcpFallbackChain(small).Solve(LemkeSolver(), M, q, {}, sol, outcome));
  EXPECT_NE(outcome.attempts.find("order 7 above the enumeration limit 6"), std::string::npos) << outcome.attempts;
}

TEST(LcpFallbackChain, ASolvedLcpNeedsNoFallbackAndAnInfeasibleOneIsNotForced) {
  const Matrix M = Matrix::Identity(2, 2);
  const Vector q = (Vector(2) << -1.0, 2.0).finished();
  LcpResult sol;
  LcpFallbackChain::Outcome outcome;
  ASSERT_TRUE(LcpFallbackChain().Solve(LemkeSolver(), M, q, {}, sol, outcome));
  EXPECT_EQ(outcome.rescuer, -1);
  EXPECT_TRUE(outcome.attempts.empty());
  // No v >= 0 with M v + q >= 0 (README: lcp_Pang_isolated_sol_perturbed): every method fails.
  const LcpProblem p = ReadLcpFile(siconos("lcp_Pang_isolated_sol_perturbed.dat"));
  EXPECT_FALSE(LcpFallbackChain().Solve(LemkeSolver(), p.M, p.q, {}, sol, outcome));
  EXPECT_NE(sol.status, LcpStatus::kSolved);
  EXPECT_NE(outcome.attempts.find("'enum': infeasible"), std::string::npos) << outcome.attempts;
}

TEST(LcpRescueCounts, SumAndNames) {
  LcpRescueCounts a, b;
  a.by_method = {1, 0, 2, 3};
  b.by_method = {0, 4, 0, 1};
  a += b;
  EXPECT_EQ(a.total(), 11);
  EXPECT_EQ(a.by_method[3], 4);
  EXPECT_STREQ(LcpRescueCounts::name(0), "lemke");
  EXPECT_STREQ(LcpRescueCounts::name(3), "enum");
  EXPECT_THROW(LcpFallbackChain(LcpFallbackChain::Options{true, 21}), InputError);
}

}  // namespace lcp_fallback_chain_test
}  // namespace abut::contact
