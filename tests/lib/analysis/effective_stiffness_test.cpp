#include "lib/analysis/effective_stiffness.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>

#include "lib/core/errors.hpp"

namespace abut {
namespace effective_stiffness_test {

// Two uncoupled "structures" of sizes 3 and 4 with random SPD M, K, C blocks, and
// interface columns joining them.
struct TwoBlocks {
  SparseMatrix M, C, K, B;
  std::vector<DofBlock> blocks{{0, 3, "A"}, {3, 4, "B"}};
  explicit TwoBlocks(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto spd = [&](int n, double shift) {
      Matrix a(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) a(i, j) = u(rng);
      return Matrix(a * a.transpose() + shift * Matrix::Identity(n, n));
    };
    Matrix m = Matrix::Zero(7, 7), c = m, k = m;
    m.block(0, 0, 3, 3) = spd(3, 1.0);
    m.block(3, 3, 4, 4) = spd(4, 1.0);
    k.block(0, 0, 3, 3) = 100 * spd(3, 1.0);
    k.block(3, 3, 4, 4) = 100 * spd(4, 1.0);
    c.block(0, 0, 3, 3) = spd(3, 0.1);
    c.block(3, 3, 4, 4) = spd(4, 0.1);
    Matrix b = Matrix::Zero(7, 2);
    b(0, 0) = 1.0, b(3, 0) = -1.0;  // a pair between A's DOF 0 and B's DOF 0
    b(1, 1) = 1.0, b(4, 1) = -1.0;
    M = m.sparseView(), C = c.sparseView(), K = k.sparseView(), B = b.sparseView();
  }
};

TEST(EffectiveStiffness, SolveAndCompliancesMatchDenseAlgebra) {
  const TwoBlocks s(7);
  for (int limit : {400, 1}) {  // dense blocks, then sparse LDLT blocks
    EffectiveStiffness es(s.M, s.C, s.K, s.blocks, s.B, {.dense_block_limit = limit, .cache_capacity = 4});
    const integrators::EffectiveCoefficients c{2.0 / (0.01 * 0.01), 11.0 / (6 * 0.01)};
    const auto& f = es.factor(c);
    const Matrix Khat = Matrix(c.a0 * s.M + c.a1 * s.C + s.K);
    const Matrix Phi = Khat.llt().solve(Matrix(s.B));
    const Matrix W = Matrix(s.B).transpose() * Phi;
    // Cholesky backward error: a few eps times cond(K_hat) (~1e2 here) relative.
    const double tol = 1e3 * std::numeric_limits<double>::epsilon();
    EXPECT_LT((Matrix(f.Phi) - Phi).norm(), tol * Phi.norm());
    EXPECT_LT((Matrix(f.W) - W).norm(), tol * W.norm());
    Vector b = Vector::LinSpaced(7, -1.0, 2.0), x;
    es.Solve(f, b, x);
    EXPECT_LT((Khat * x - b).norm(), tol * b.norm() * Khat.norm());
  }
}

TEST(EffectiveStiffness, FactorizesOncePerCoefficientPair) {
  const TwoBlocks s(3);
  EffectiveStiffness es(s.M, s.C, s.K, s.blocks, s.B, {.dense_block_limit = 400, .cache_capacity = 2});
  const integrators::EffectiveCoefficients c1{1e4, 1e2}, c2{4e4, 2e2}, c3{9e4, 3e2};
  for (int i = 0; i < 10; ++i) (void)es.factor(c1);
  EXPECT_EQ(es.factorizations(), 1);
  (void)es.factor(c2);
  (void)es.factor(c1);
  EXPECT_EQ(es.factorizations(), 2);
  (void)es.factor(c3);  // evicts c2, the least recently used
  (void)es.factor(c1);
  EXPECT_EQ(es.factorizations(), 3);
  (void)es.factor(c2);
  EXPECT_EQ(es.factorizations(), 4);
}

TEST(EffectiveStiffness, ComplianceIsSparseAcrossStructures) {
  // A third block untouched by B: Phi has no entries there.
  TwoBlocks s(11);
  EffectiveStiffness es(s.M, s.C, s.K, s.blocks, s.B);
  const auto& f = es.factor({1e4, 1e2});
  EXPECT_EQ(f.W.rows(), 2);
  EXPECT_EQ(f.Phi.nonZeros(), 2 * 7);
}

TEST(EffectiveStiffness, IndefiniteBlockNamesTheStructure) {
  TwoBlocks s(5);
  SparseMatrix K = s.K;
  K.coeffRef(4, 4) = -1e9;  // structure B loses definiteness
  EffectiveStiffness es(s.M, s.C, K, s.blocks, s.B);
  try {
    (void)es.factor({1.0, 0.0});
    FAIL() << "expected LossOfDefinitenessError";
  } catch (const LossOfDefinitenessError& e) {
    EXPECT_EQ(e.structure(), "B");
  }
}

TEST(EffectiveStiffness, RejectsBlocksThatDoNotCover) {
  const TwoBlocks s(1);
  EXPECT_THROW(EffectiveStiffness(s.M, s.C, s.K, {{0, 3, "A"}}, s.B), InputError);
}

}  // namespace effective_stiffness_test
}  // namespace abut
