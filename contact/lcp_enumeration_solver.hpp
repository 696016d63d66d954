#pragma once
// Complete enumeration of the complementary bases of LCP(M, q) (see lcp_solver.hpp).
//
// A solution v with support alpha = {i : v_i > 0} satisfies w_alpha = 0, i.e.
//     M(alpha,alpha) v_alpha = -q_alpha,   v_alpha >= 0,
//     w_rest = q_rest + M(rest,alpha) v_alpha >= 0.
// Trying all 2^n subsets alpha (each an LU of M(alpha,alpha)) finds every solution
// whose principal submatrix on its support is nonsingular: for a nondegenerate M
// (all principal minors nonzero, e.g. a P-matrix) that is every solution, so
// enumeration is exact and, when no subset works, proves there is no solution.
// Subsets with a numerically singular M(alpha,alpha) are skipped and counted;
// when some were skipped and none worked, a feasibility test decides: if no
// v >= 0 has M v + q >= 0 the status is kInfeasible, else kSingularPivot (a
// solution may exist on a singular basis: enumeration cannot say).
// Cost O(2^n n^3): exact for n <= 16 (Options::max_size), kTooLarge beyond.
// Used as the reference of the solver contract tests.
#include <vector>

#include <memory>

#include "contact/lcp_solver.hpp"

namespace abut::contact {

class EnumerationSolver final : public LcpSolver {
 public:
  struct Options {
    double tolerance = 1e-10;  // residual tolerance, relative to 1 + ||q||_inf; > 0
    int max_size = 16;         // largest n enumerated (2^n bases); 1..24
    double pivot_tolerance = 4.0 * 2.220446049250313e-16;  // relative LU pivot threshold (lcp_dense_lu.hpp)
  };

  EnumerationSolver();
  explicit EnumerationSolver(const Options& options);
  // From the named options "tolerance", "max_size", "pivot_tolerance" (defaults and ranges as Options).
  static std::unique_ptr<LcpSolver> FromParameters(Parameters& p);

  std::string name() const override { return "enum"; }
  double tolerance() const override { return options_.tolerance; }
  const Options& options() const { return options_; }

 private:
  void DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start, LcpResult& result) const override;
  Options options_;
};

// Every distinct basic solution of LCP(M, q) (for tests and diagnostics).
struct LcpEnumeration {
  std::vector<Vector> solutions;        // distinct (to 1e-9 relative) solutions, residual within tolerance
  std::vector<std::vector<bool>> bases; // for each solution, the first subset alpha that produced it
  int singular_bases = 0;               // subsets skipped because M(alpha,alpha) is singular
  int bases_tried = 0;                  // 2^n
};

// Throws InputError when n > options.max_size.
LcpEnumeration enumerateLcpSolutions(const Matrix& M, const Vector& q,
                                     const EnumerationSolver::Options& options = EnumerationSolver::Options());

}  // namespace abut::contact
