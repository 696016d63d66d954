#pragma once
// Block principal pivoting (Judice and Pires 1994) for LCP(M, q) (see lcp_solver.hpp).
//
// A guess alpha of the support defines the complementary basic solution
//     v_alpha = -M(alpha,alpha)^-1 q_alpha,  v_rest = 0,  w_rest = q_rest + M(rest,alpha) v_alpha,
// (one LU of order |alpha| per iteration). The infeasible set
//     Y = {i in alpha : v_i < 0} u {i not in alpha : w_i < 0}
// is exchanged as a block (every i in Y flips in or out of alpha) while the number
// of infeasibilities |Y| keeps decreasing or has failed to for at most
// Options::max_block_tries block steps; past that (a cycle is likely), the solve
// goes on with Murty's least-index method warm-started from alpha
// (Options::murty_fallback, the default), or, as Judice and Pires do, one step flips
// only the largest index of Y until |Y| beats its best value again.
// For a P-matrix this hybrid is finite (Judice and Pires, Computers Ops Res 21,
// 1994, 587-596; also Portugal, Judice, Vicente 1994) and typically takes a few
// iterations; warm-started from the previous time step's active set it usually
// takes one. A singular or negative-determinant M(alpha,alpha) proves M is not P;
// after a block step it is retried as a single-index step from the previous alpha,
// after a single-index step it is reported (kSingularPivot / kNotPMatrix).
// iterations = number of LU solves (+ Murty pivots after a fallback).
#include <memory>

#include "contact/lcp_solver.hpp"

namespace abut::contact {

class BlockPrincipalPivotingSolver final : public LcpSolver {
 public:
  struct Options {
    double tolerance = 1e-10;   // residual tolerance, relative to 1 + ||q||_inf; > 0
    int max_iterations = 1000;  // LU solves, then kNoConvergence; >= 1
    int max_block_tries = 3;    // block steps without a new best |Y| before a single-index step; >= 0
    // true: the first time block steps stall, finish with MurtyPivotingSolver warm-started
    // from the current alpha (O(n^2) per pivot); false: Judice-Pires single-index
    // steps here, one LU each (returning to block steps when |Y| improves).
    bool murty_fallback = true;
    double pivot_tolerance = 4.0 * 2.220446049250313e-16;  // relative LU pivot threshold (lcp_dense_lu.hpp)
  };

  BlockPrincipalPivotingSolver();
  explicit BlockPrincipalPivotingSolver(const Options& options);
  // From the named options "tolerance", "max_iterations", "max_block_tries", "murty_fallback", "pivot_tolerance" (defaults and ranges as Options).
  static std::unique_ptr<LcpSolver> FromParameters(Parameters& p);

  std::string name() const override { return "bpp"; }
  double tolerance() const override { return options_.tolerance; }
  const Options& options() const { return options_; }

 private:
  void DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start, LcpResult& result) const override;
  Options options_;
};

}  // namespace abut::contact
