// The NVI contract of LcpSolver::Solve(): input checks and the independent
// validation of whatever DoSolve() claims.
#include "contact/lcp_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lib/core/errors.hpp"

namespace abut::contact {
namespace lcp_solver_test {

// A solver that returns a fixed v and claims kSolved: Solve() must check it.
class FixedAnswer final : public LcpSolver {
 public:
  explicit FixedAnswer(Vector v) : v_(std::move(v)) {}
  std::string name() const override { return "fixed"; }
  double tolerance() const override { return 1e-10; }

 private:
  void DoSolve(const Matrix&, const Vector&, const std::vector<bool>&, LcpResult& r) const override {
    r.v = v_;
    r.iterations = 7;
    r.status = LcpStatus::kSolved;
  }
  Vector v_;
};

TEST(LcpSolver, ToStringNamesEveryStatus) {
  EXPECT_STREQ(toString(LcpStatus::kSolved), "solved");
  EXPECT_STREQ(toString(LcpStatus::kRayTermination), "ray termination");
  EXPECT_STREQ(toString(LcpStatus::kNoConvergence), "no convergence");
  EXPECT_STREQ(toString(LcpStatus::kSingularPivot), "singular pivot");
  EXPECT_STREQ(toString(LcpStatus::kNotPMatrix), "not P");
  EXPECT_STREQ(toString(LcpStatus::kInfeasible), "infeasible");
  EXPECT_STREQ(toString(LcpStatus::kTooLarge), "too large");
  EXPECT_STREQ(toString(LcpStatus::kInaccurate), "inaccurate");
}

TEST(LcpSolver, ResidualIsZeroExactlyAtASolution) {
  // M = I, q = (-1, 2): solution v = (1, 0), w = (0, 2).
  const Matrix M = Matrix::Identity(2, 2);
  const Vector q = (Vector(2) << -1.0, 2.0).finished();
  EXPECT_EQ(complementarityResidual(M, q, (Vector(2) << 1.0, 0.0).finished()), 0.0);
  // v = (0.5, 0): w = (-0.5, 2) -> min = -0.5.
  EXPECT_EQ(complementarityResidual(M, q, (Vector(2) << 0.5, 0.0).finished()), 0.5);
  // a negative v counts: v = (1, -3): w = (0, -1) -> |min(-3, -1)| = 3.
  EXPECT_EQ(complementarityResidual(M, q, (Vector(2) << 1.0, -3.0).finished()), 3.0);
  EXPECT_TRUE(std::isnan(complementarityResidual(M, q, (Vector(2) << NAN, 0.0).finished())));
  EXPECT_THROW((void)complementarityResidual(M, q, Vector(3)), InputError);
}

TEST(LcpSolver, CorrectAnswerIsKeptAndWActiveFilled) {
  const Matrix M = Matrix::Identity(2, 2);
  const Vector q = (Vector(2) << -1.0, 2.0).finished();
  const LcpResult r = FixedAnswer((Vector(2) << 1.0, 0.0).finished()).Solve(M, q);
  EXPECT_EQ(r.status, LcpStatus::kSolved);
  EXPECT_EQ(r.iterations, 7);
  EXPECT_EQ(r.w, (Vector(2) << 0.0, 2.0).finished());
  EXPECT_EQ(r.active, (std::vector<bool>{true, false}));
  EXPECT_EQ(r.residual, 0.0);
}

TEST(LcpSolver, WrongOrNonFiniteAnswerIsNeverSolved) {
  const Matrix M = Matrix::Identity(2, 2);
  const Vector q = (Vector(2) << -1.0, 2.0).finished();
  // Residual 1e-9 > 1e-10 * (1 + 2): just outside the tolerance.
  const LcpResult off = FixedAnswer((Vector(2) << 1.0 - 1e-9, 0.0).finished()).Solve(M, q);
  EXPECT_EQ(off.status, LcpStatus::kInaccurate);
  EXPECT_NEAR(off.residual, 1e-9, 2.3e-16);  // 1 - 1e-9 is rounded to eps(1)
  // Residual 2e-10 < 3e-10: inside.
  EXPECT_EQ(FixedAnswer((Vector(2) << 1.0 - 2e-10, 0.0).finished()).Solve(M, q).status, LcpStatus::kSolved);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(FixedAnswer((Vector(2) << NAN, 0.0).finished()).Solve(M, q).status, LcpStatus::kInaccurate);
  const LcpResult r = FixedAnswer((Vector(2) << inf, 0.0).finished()).Solve(M, q);
  EXPECT_EQ(r.status, LcpStatus::kInaccurate);
  EXPECT_EQ(r.active, (std::vector<bool>{false, false}));
}

TEST(LcpSolver, BadInputThrowsNamingTheField) {
  const FixedAnswer s(Vector::Zero(2));
  const auto message = [&](const Matrix& M, const Vector& q, const std::vector<bool>& ws = {}) -> std::string {
    try {
      (void)s.Solve(M, q, ws);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no throw";
  };
  EXPECT_NE(message(Matrix::Identity(2, 3), Vector::Zero(2)).find("'M' has value '2x3'"), std::string::npos);
  EXPECT_NE(message(Matrix::Identity(2, 2), Vector::Zero(3)).find("'q' has value 'size 3'"), std::string::npos);
  Matrix bad = Matrix::Identity(2, 2);
  bad(1, 0) = NAN;
  EXPECT_NE(message(bad, Vector::Zero(2)).find("M(1,0)"), std::string::npos);
  Vector badq = Vector::Zero(2);
  badq[1] = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(Matrix::Identity(2, 2), badq).find("q(1)"), std::string::npos);
  EXPECT_NE(message(Matrix::Identity(2, 2), Vector::Zero(2), {true}).find("warm_start"), std::string::npos);
}

TEST(LcpSolver, EmptyProblemIsSolved) {
  const LcpResult r = FixedAnswer(Vector()).Solve(Matrix(0, 0), Vector(0));
  EXPECT_EQ(r.status, LcpStatus::kSolved);
  EXPECT_EQ(r.v.size(), 0);
}

}  // namespace lcp_solver_test
}  // namespace abut::contact
