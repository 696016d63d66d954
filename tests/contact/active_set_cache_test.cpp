// ActiveSetCache: a hit reproduces the hand-solved LCP on the remembered set, a
// miss (negative v_A, negative w off the set, singular M_AA) leaves it to the
// solver, Invalidate() and a changed set refactor M_AA.
#include "contact/active_set_cache.hpp"

#include <gtest/gtest.h>

namespace abut::contact {
namespace active_set_cache_test {

Matrix mat2(double a, double b, double c, double d) {
  Matrix M(2, 2);
  M << a, b, c, d;
  return M;
}
Vector vec2(double a, double b) {
  Vector v(2);
  v << a, b;
  return v;
}
LcpResult solved(const Vector& v) {
  LcpResult r;
  r.status = LcpStatus::kSolved;
  r.v = v;
  return r;
}

constexpr double kCacheTol = 1e-12;

TEST(ActiveSetCache, EmptyCacheMissesAndIgnoresUnsolvedAnswers) {
  ActiveSetCache cache;
  LcpResult sol;
  EXPECT_FALSE(cache.valid());
  EXPECT_FALSE(cache.Try(mat2(2, 1, 1, 2), vec2(-1, 1), kCacheTol, sol));
  LcpResult failed = solved(vec2(0.5, 0.0));
  failed.status = LcpStatus::kNoConvergence;
  cache.Remember(failed);
  EXPECT_FALSE(cache.valid());
}

TEST(ActiveSetCache, HitSolvesOnTheRememberedSet) {
  // M = [2 1; 1 2]: with A = {0}, v_0 = -q_0 / 2 and w_1 = v_0 + q_1.
  const Matrix M = mat2(2, 1, 1, 2);
  ActiveSetCache cache;
  cache.Remember(solved(vec2(0.5, 0.0)));  // the solution for q = (-1, 1)
  ASSERT_TRUE(cache.valid());
  LcpResult sol;
  sol.iterations = 7;
  ASSERT_TRUE(cache.Try(M, vec2(-2, 1), kCacheTol, sol));  // v = (1, 0), w = (0, 2)
  EXPECT_EQ(sol.status, LcpStatus::kSolved);
  EXPECT_DOUBLE_EQ(sol.v[0], 1.0);
  EXPECT_EQ(sol.v[1], 0.0);
  EXPECT_DOUBLE_EQ(sol.w[1], 2.0);
  EXPECT_EQ(sol.iterations, 0);
  EXPECT_EQ(sol.active, (std::vector<bool>{true, false}));
}

TEST(ActiveSetCache, MissWhenTheSetNoLongerFits) {
  const Matrix M = mat2(2, 1, 1, 2);
  ActiveSetCache cache;
  cache.Remember(solved(vec2(0.5, 0.0)));
  LcpResult sol;
  // v_0 = -0.5 < 0.
  EXPECT_FALSE(cache.Try(M, vec2(1, -1), kCacheTol, sol));
  // v_0 = 0.5 >= 0 but w_1 = 0.5 - 3 < 0: the validation refuses it.
  EXPECT_FALSE(cache.Try(M, vec2(-1, -3), kCacheTol, sol));
  // A miss keeps the set: the next fitting q hits again.
  EXPECT_TRUE(cache.valid());
  EXPECT_TRUE(cache.Try(M, vec2(-1, 1), kCacheTol, sol));
}

TEST(ActiveSetCache, EmptySetHitsOnlyForNonnegativeQ) {
  const Matrix M = mat2(2, 1, 1, 2);
  ActiveSetCache cache;
  cache.Remember(solved(vec2(0.0, 0.0)));
  LcpResult sol;
  ASSERT_TRUE(cache.Try(M, vec2(1, 3), kCacheTol, sol));
  EXPECT_EQ(sol.v, vec2(0, 0));
  EXPECT_EQ(sol.active, (std::vector<bool>{false, false}));
  EXPECT_FALSE(cache.Try(M, vec2(-1, 3), kCacheTol, sol));
}

TEST(ActiveSetCache, ChangedSetRefactorsTheBlock) {
  // Distinct diagonals: a stale LU of M_00 = 2 would give v_1 = 1 instead of 0.5.
  const Matrix M = mat2(2, 1, 1, 4);
  ActiveSetCache cache;
  LcpResult sol;
  cache.Remember(solved(vec2(0.5, 0.0)));
  ASSERT_TRUE(cache.Try(M, vec2(-1, 1), kCacheTol, sol));  // factors M_AA for A = {0}
  cache.Remember(solved(vec2(0.0, 0.5)));
  ASSERT_TRUE(cache.Try(M, vec2(1, -2), kCacheTol, sol));  // A = {1}: v_1 = 2 / 4
  EXPECT_EQ(sol.v[0], 0.0);
  EXPECT_DOUBLE_EQ(sol.v[1], 0.5);
  EXPECT_DOUBLE_EQ(sol.w[0], 1.5);
  EXPECT_EQ(sol.active, (std::vector<bool>{false, true}));
}

TEST(ActiveSetCache, InvalidateForgetsTheSetAndItsFactorization) {
  ActiveSetCache cache;
  LcpResult sol;
  cache.Remember(solved(vec2(0.5, 0.0)));
  ASSERT_TRUE(cache.Try(mat2(2, 1, 1, 4), vec2(-1, 1), kCacheTol, sol));
  cache.Invalidate();
  EXPECT_FALSE(cache.valid());
  EXPECT_FALSE(cache.Try(mat2(2, 1, 1, 4), vec2(-1, 1), kCacheTol, sol));
  // The same set remembered for a new M: M_00 = 4 now (the stale 2 would give v_0 = 2).
  cache.Remember(solved(vec2(0.5, 0.0)));
  const Matrix M2 = mat2(4, 1, 1, 4);
  ASSERT_TRUE(cache.Try(M2, vec2(-4, 1), kCacheTol, sol));
  EXPECT_DOUBLE_EQ(sol.v[0], 1.0);
}

TEST(ActiveSetCache, SingularBlockForgetsTheSet) {
  ActiveSetCache cache;
  LcpResult sol;
  cache.Remember(solved(vec2(0.5, 0.5)));
  EXPECT_FALSE(cache.Try(mat2(1, 1, 1, 1), vec2(-1, -1), kCacheTol, sol));
  EXPECT_FALSE(cache.valid());
}

}  // namespace active_set_cache_test
}  // namespace abut::contact
