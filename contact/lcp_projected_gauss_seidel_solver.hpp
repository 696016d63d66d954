#pragma once
// Projected Gauss-Seidel / SOR for LCP(M, q) (see lcp_solver.hpp).
//
// One sweep, for i = 1..n in order, with w = M v + q kept current:
//     v_i <- max(0, v_i - omega * w_i / M_ii),   then  w <- w + (change of v_i) M(:, i).
// Converges for symmetric positive semidefinite M with positive diagonal and
// 0 < omega < 2 (Cryer 1971; CPS 2009, section 5.2), and for H-matrices with positive
// diagonal when omega <= 1; linearly, at a rate that degrades with the condition
// of M (so it is for large, well-conditioned problems and warm starts, not for an
// exact answer on hard ones). Stops when max_i |min(v_i, w_i)| is within half the
// acceptance tolerance, or after max_sweeps (kNoConvergence). A diagonal entry
// M_ii <= 0 means M is not P (and the sweep is undefined): kNotPMatrix.
// Warm start: v_0 = max(0, -M(alpha,alpha)^-1 q_alpha) on the given set alpha (one LU),
// v_0 = 0 without one; iterations = sweeps.
#include <memory>

#include "contact/lcp_solver.hpp"

namespace abut::contact {

class ProjectedGaussSeidelSolver final : public LcpSolver {
 public:
  struct Options {
    double relaxation = 1.0;   // omega: 1 Gauss-Seidel, (1, 2) over-relaxation; in (0, 2)
    double tolerance = 1e-10;  // residual tolerance, relative to 1 + ||q||_inf; > 0
    int max_sweeps = 10000;    // sweep limit, then kNoConvergence; >= 1
  };

  ProjectedGaussSeidelSolver();
  explicit ProjectedGaussSeidelSolver(const Options& options);
  // From the named options "relaxation", "tolerance", "max_sweeps" (defaults and ranges as Options).
  static std::unique_ptr<LcpSolver> FromParameters(Parameters& p);

  std::string name() const override { return "pgs"; }
  double tolerance() const override { return options_.tolerance; }
  const Options& options() const { return options_; }

 private:
  void DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start, LcpResult& result) const override;
  Options options_;
};

}  // namespace abut::contact
