// Every file of shared/lcp-cases/siconos with every solver, asserting what each
// solver is entitled to (the README's table: P-matrix or not, solvable or not).
#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <string>

#include "contact/lcp_solver_registry.hpp"
#include "contact/p_matrix.hpp"
#include "lib/io/lcp_file.hpp"

namespace abut::contact {
namespace lcp_siconos_cases_test {

enum class Kind {
  kSpd,          // symmetric positive definite: every solver must solve (PGS converges)
  kP,            // P-matrix (not symmetric): every pivoting solver must solve
  kSolvable,     // not P, but a solution exists (README "basic solutions >= 1")
  kInfeasible,   // no v >= 0 with M v + q >= 0
};

struct Case {
  const char* file;
  int n;
  Kind kind;
  // Lemke is not guaranteed off P-matrices; its outcome on those is pinned: it
  // solves all of them except the bimatrix game lcp_CPS_3 (as Siconos' Lemke, with
  // the same covering vector of ones: README "Lemke fails"); lcp_tobenna is the
  // one only Lemke solves in Siconos.
  bool lemke_solves;
  bool symmetric;  // README's "symmetric" column
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

const Case kCases[] = {
    {"lcp_CPS_1.dat", 2, Kind::kSolvable, true, true},
    {"lcp_CPS_2.dat", 3, Kind::kSolvable, true, false},
    {"lcp_CPS_3.dat", 4, Kind::kSolvable, false, false},
    {"lcp_CPS_4.dat", 4, Kind::kSolvable, true, false},
    {"lcp_CPS_4bis.dat", 4, Kind::kSolvable, true, false},
    {"lcp_CPS_5.dat", 2, Kind::kSolvable, true, true},
    {"lcp_Pang_isolated_sol.dat", 3, Kind::kSolvable, true, false},
    {"lcp_Pang_isolated_sol_perturbed.dat", 3, Kind::kInfeasible, false, false},
    {"lcp_deudeu.dat", 2, Kind::kSpd, true, true},
    {"lcp_deudeu_block.dat", 2, Kind::kSpd, true, true},
    {"lcp_enum_fails.dat", 9, Kind::kSolvable, true, false},
    {"lcp_exp_murty.dat", 6, Kind::kP, true, false},
    {"lcp_exp_murty2.dat", 6, Kind::kP, true, false},
    {"lcp_inf_sol_perturbed.dat", 3, Kind::kSolvable, true, false},
    {"lcp_mmc.dat", 26, Kind::kSpd, true, true},
    {"lcp_ortiz.dat", 4, Kind::kP, true, false},
    {"lcp_ortiz_block.dat", 4, Kind::kP, true, false},
    {"lcp_tobenna.dat", 40, Kind::kSolvable, true, false},
    {"lcp_trivial.dat", 9, Kind::kSpd, true, true},
    {"lcp_trivial_block.dat", 9, Kind::kSpd, true, true},
};

std::string path(const char* file) { return std::string(ABUT_SHARED_DIR) + "/lcp-cases/siconos/" + file; }

class SiconosCase : public ::testing::TestWithParam<Case> {};

TEST_P(SiconosCase, EverySolverGetsTheRightStatus) {
  const Case& c = GetParam();
  const LcpProblem p = ReadLcpFile(path(c.file));
  ASSERT_EQ(p.q.size(), c.n);
  const double bar = 1e-9 * (1.0 + p.q.lpNorm<Eigen::Infinity>());  // the acceptance bar
  const bool symmetric = (p.M - p.M.transpose()).lpNorm<Eigen::Infinity>() == 0.0;
  EXPECT_EQ(symmetric, c.symmetric) << "README: symmetric column";
  if (c.kind == Kind::kSpd || c.kind == Kind::kP) {
    EXPECT_TRUE(isPMatrix(p.M).isP()) << c.file;
  } else if (c.n <= 16) {
    EXPECT_EQ(isPMatrix(p.M).verdict, PMatrixVerdict::kNo) << c.file;
  }

  for (const std::string& name : lcpSolverNames()) {
    SCOPED_TRACE(std::string(c.file) + " with " + name);
    const LcpResult r = makeLcpSolver(name)->Solve(p.M, p.q);
    // Whatever a solver says, it never reports a wrong or non-finite v as solved.
    if (r.solved()) {
      EXPECT_TRUE(r.v.allFinite());
      EXPECT_LE(r.residual, bar);
    }
    if (c.kind == Kind::kInfeasible) {
      EXPECT_FALSE(r.solved());
    } else {
      EXPECT_NE(r.status, LcpStatus::kInfeasible);  // never a false proof
    }
    if (name == "enum") {
      if (c.n > 16) {
        EXPECT_EQ(r.status, LcpStatus::kTooLarge);
      } else {
        EXPECT_EQ(r.status, c.kind == Kind::kInfeasible ? LcpStatus::kInfeasible : LcpStatus::kSolved);
      }
    } else if (name == "lemke") {
      EXPECT_EQ(r.status, c.lemke_solves ? LcpStatus::kSolved : LcpStatus::kRayTermination);
    } else if (name == "murty" || name == "bpp") {
      if (c.kind == Kind::kSpd || c.kind == Kind::kP) {
        EXPECT_EQ(r.status, LcpStatus::kSolved);
      }
    } else if (name == "pgs") {
      if (c.kind == Kind::kSpd) {
        EXPECT_EQ(r.status, LcpStatus::kSolved);
      }
      if (p.M.diagonal().minCoeff() <= 0.0) {
        EXPECT_EQ(r.status, LcpStatus::kNotPMatrix);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllFiles, SiconosCase, ::testing::ValuesIn(kCases), [](const auto& info) {
  std::string s = info.param.file;
  s = s.substr(0, s.find('.'));
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
});

TEST(SiconosCases, MurtysExponentialExamples) {
  // Murty (1988) chapter 6: on lcp_exp_murty2 Lemke needs 2^n = 64 pivots, and on
  // both files the least-index principal pivoting needs 2^n - 1 = 63 (n = 6);
  // block pivoting, with whole-block exchanges, needs n + 1 = 7 LU solves.
  const LcpProblem m1 = ReadLcpFile(path("lcp_exp_murty.dat"));
  const LcpProblem m2 = ReadLcpFile(path("lcp_exp_murty2.dat"));
  EXPECT_EQ(LemkeSolver().Solve(m2.M, m2.q).iterations, 64);
  EXPECT_EQ(MurtyPivotingSolver().Solve(m1.M, m1.q).iterations, 63);
  EXPECT_EQ(MurtyPivotingSolver().Solve(m2.M, m2.q).iterations, 63);
  EXPECT_EQ(BlockPrincipalPivotingSolver().Solve(m2.M, m2.q).iterations, 7);
}

TEST(SiconosCases, IsolatedSolutionOfPang) {
  // README: the isolated solution z = (1, 0, 0).
  const LcpProblem p = ReadLcpFile(path("lcp_Pang_isolated_sol.dat"));
  for (const char* name : {"lemke", "enum"}) {
    const LcpResult r = makeLcpSolver(name)->Solve(p.M, p.q);
    ASSERT_TRUE(r.solved()) << name;
    EXPECT_LE((r.v - Vector::Unit(3, 0)).lpNorm<Eigen::Infinity>(), 1e-12) << name;
  }
}

TEST(SiconosCases, ContinuumOfCps1) {
  // README: M = ones(2,2), q = (-1,-1): every z >= 0 with z1 + z2 = 1 solves it.
  const LcpProblem p = ReadLcpFile(path("lcp_CPS_1.dat"));
  for (const std::string& name : lcpSolverNames()) {
    const LcpResult r = makeLcpSolver(name)->Solve(p.M, p.q);
    ASSERT_TRUE(r.solved()) << name;
    EXPECT_NEAR(r.v.sum(), 1.0, 1e-10 * 2) << name;  // the residual tolerance, 1e-10 (1 + |q|)
  }
}

}  // namespace lcp_siconos_cases_test
}  // namespace abut::contact
