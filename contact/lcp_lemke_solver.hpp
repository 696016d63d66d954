#pragma once
// Lemke's complementary pivoting method for LCP(M, q) (see lcp_solver.hpp), with
// the lexicographic rule against cycling.
//
// Augmented problem with the covering vector d = (1, ..., 1) and an artificial z0:
//     w = q + M z + d z0,   w, z, z0 >= 0,   w^T z = 0.
// Start: z0 = max_i(-q_i) makes w >= 0 (one pivot); then each pivot brings in the
// complement of the variable that just left, the leaving one chosen by the
// minimum ratio test, until z0 leaves (a solution) or the entering column has no
// positive entry (a secondary ray: kRayTermination). Ties in the ratio test are
// broken lexicographically on the rows of B^-1 (B the basis) divided by the pivot
// column (Cottle-Pang-Stone 2009, section 4.4; Murty 1988, section 2.3), which
// keeps every tableau row lexicographically positive, so no basis repeats and the
// method ends; when z0's row ties on the ratio it leaves at once.
// Guarantees: for a P-matrix, and more generally for copositive-plus M with a
// feasible problem, Lemke ends with a solution (CPS 2009, theorems 4.4.13-4.4.14);
// for other M a ray does not prove that no solution exists.
// Cost per pivot n (n + 2) multiply-adds on the compact tableau (the columns of the
// n + 1 nonbasic variables and B^-1 q; B^-1 for the lexicographic rule is read off it);
// the number of pivots is often about the number of positive v_i but can be
// exponential (Murty's examples, lcp_exp_murty2.dat). The final v is re-solved on
// its support by a fresh LU when the tableau answer misses the tolerance
// (ill-conditioned M). Warm starts are ignored.
#include <memory>

#include "contact/lcp_solver.hpp"

namespace abut::contact {

class LemkeSolver final : public LcpSolver {
 public:
  struct Options {
    double tolerance = 1e-10;        // residual tolerance, relative to 1 + ||q||_inf; > 0
    int max_pivots = 10000;          // pivot limit, then kNoConvergence; >= 1
    double pivot_tolerance = 1e-14;  // a pivot-column entry counts as positive if > this * max|column|; [0, 1e-3]
    double tie_tolerance = 1e-12;    // two ratios tie if they differ by <= this * (1 + |ratio|); [0, 1e-3]
    // false: ties go to the first row instead (no anti-cycling guarantee; only to
    // demonstrate in tests why the lexicographic rule is there).
    bool lexicographic = true;
  };

  LemkeSolver();
  explicit LemkeSolver(const Options& options);
  // From the named options "tolerance", "max_pivots", "pivot_tolerance", "tie_tolerance" (defaults and ranges as Options).
  static std::unique_ptr<LcpSolver> FromParameters(Parameters& p);

  std::string name() const override { return "lemke"; }
  double tolerance() const override { return options_.tolerance; }
  const Options& options() const { return options_; }

 private:
  void DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start, LcpResult& result) const override;
  Options options_;
};

// True only when {v >= 0 : M v + q >= 0} is proven empty: Lemke on the LCP of the
// feasibility LP (its matrix [[0, -M^T], [M, 0]] is skew-symmetric, hence
// copositive-plus) ends in a ray, which for copositive-plus matrices proves the
// LP infeasible (CPS 2009, theorem 4.4.13). False when feasible or undecided.
bool isProvenInfeasible(const Matrix& M, const Vector& q);

}  // namespace abut::contact
