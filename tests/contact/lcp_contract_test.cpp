// The LcpSolver contract (tests/contracts/lcp_solver_contract.hpp) for every
// solver makeLcpSolver() builds, and proof that the contract can fail: a sloppy
// solver (within its own loose tolerance, so Solve()'s check lets it through)
// and enumeration compared with itself would not be caught otherwise.
#include "tests/contracts/lcp_solver_contract.hpp"

#include <gtest/gtest-spi.h>

#include <set>

#include "contact/lcp_solver_registry.hpp"

namespace abut::contracts {
namespace lcp_contract_test {

// Pivoting methods are exact on every P-matrix; PGS only converges on symmetric
// positive definite M and on H-matrices with positive diagonal (lcp_projected_gauss_seidel_solver.hpp).
template <const char* Name, bool ExactOnP, bool IsReference = false>
struct BuiltIn {
  static constexpr const char* kName = Name;
  static constexpr bool kExactOnP = ExactOnP;
  static constexpr bool kIsReference = IsReference;
  static std::unique_ptr<contact::LcpSolver> make() { return contact::makeLcpSolver(Name); }
};
constexpr char kLemke[] = "lemke", kMurty[] = "murty", kBpp[] = "bpp", kPgs[] = "pgs", kEnum[] = "enum";
using Lemke = BuiltIn<kLemke, true>;
using Murty = BuiltIn<kMurty, true>;
using Bpp = BuiltIn<kBpp, true>;
using Pgs = BuiltIn<kPgs, false>;
using Enumeration = BuiltIn<kEnum, true, true>;

using BuiltInSolvers = ::testing::Types<Lemke, Murty, Bpp, Pgs, Enumeration>;
INSTANTIATE_TYPED_TEST_SUITE_P(BuiltIn, LcpSolverContract, BuiltInSolvers);

// A solver added to makeLcpSolver() without a case above fails here.
TEST(LcpSolverContractCoverage, EverySolverByNameIsInstantiated) {
  const std::set<std::string> covered = {Lemke::kName, Murty::kName, Bpp::kName, Pgs::kName, Enumeration::kName};
  for (const std::string& name : contact::lcpSolverNames()) EXPECT_TRUE(covered.count(name)) << name;
}

// Lemke's answer moved by 1e-7 (1 + ||q||), with a tolerance of 1e-3 so that
// Solve()'s own check still reports kSolved: the contract's 1e-9 catches it.
class SloppySolver final : public contact::LcpSolver {
 public:
  std::string name() const override { return "sloppy"; }
  double tolerance() const override { return 1e-3; }

 private:
  void DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>& warm,
               contact::LcpResult& result) const override {
    result = lemke_.Solve(M, q, warm);
    result.v.array() += 1e-7 * (1.0 + q.lpNorm<Eigen::Infinity>());
  }
  contact::LemkeSolver lemke_;
};

TEST(LcpSolverContractCanFail, ASloppySolverFailsTheConditionsAndTheComparison) {
  std::mt19937 rng(3);
  const Matrix M = lcp::randomSpd(4, rng);
  const Vector q = lcp::randomQ(4, rng);
  const SloppySolver sloppy;
  const contact::LcpResult r = sloppy.Solve(M, q);
  ASSERT_TRUE(r.solved());  // Solve()'s check let it through
  EXPECT_FALSE(lcp::solvedWithin(r, M, q));
  EXPECT_FALSE(lcp::agreesWithEnumeration(sloppy, M, q));
  EXPECT_NONFATAL_FAILURE(EXPECT_TRUE(lcp::solvesPCase<Lemke>(sloppy, M, q)), "row");
  // The reference is judged by the conditions alone: a wrong v fails them even
  // where comparing enumeration with itself would pass.
  Vector v = contact::EnumerationSolver().Solve(M, q).v;
  EXPECT_TRUE(lcp::isSolution(M, q, v, lcp::acceptance(q)));
  v[0] += 1e-6;
  EXPECT_FALSE(lcp::isSolution(M, q, v, lcp::acceptance(q)));
}

}  // namespace lcp_contract_test
}  // namespace abut::contracts
