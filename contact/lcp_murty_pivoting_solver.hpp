#pragma once
// Murty's least-index principal pivoting method for LCP(M, q) (see lcp_solver.hpp).
//
// Keep a complementary basis: for each i either w_i or v_i is basic, and the
// principal pivot transform of the tableau  w = M v + q  holds y = T x + t with y
// the basic and x the nonbasic variables (x = 0, so the basic values are t).
// While some t_i < 0, take the LEAST such index i and exchange y_i with x_i by one
// principal pivot on T_ii (O(n^2)). For a P-matrix every principal pivot transform
// is again P, so T_ii > 0, each pivot makes the new basic value -t_i / T_ii > 0, and
// the least-index rule makes the method finite (Murty 1974; CPS 2009, section 4.2;
// Murty 1988, section 4.2) though possibly after 2^n - 1 pivots.
// A pivot T_ii <= 0 proves that M is not a P-matrix (T_ii is a ratio of principal
// minors): kNotPMatrix (negative) or kSingularPivot (zero to rounding). On other M
// the method is not guaranteed and reports that rather than guessing.
// Warm start: the given set is pivoted in first (|set| pivots); if a pivot fails,
// the solve restarts cold. The final v is re-solved on its support by a fresh LU
// when the tableau answer misses the tolerance.
#include <memory>

#include "contact/lcp_solver.hpp"

namespace abut::contact {

class MurtyPivotingSolver final : public LcpSolver {
 public:
  struct Options {
    double tolerance = 1e-10;  // residual tolerance, relative to 1 + ||q||_inf; > 0
    int max_pivots = 100000;   // pivot limit, then kNoConvergence; >= 1
    double pivot_tolerance = 1e-13;  // |T_ii| <= this * max|M| counts as a zero pivot; [0, 1e-3]
  };

  MurtyPivotingSolver();
  explicit MurtyPivotingSolver(const Options& options);
  // From the named options "tolerance", "max_pivots", "pivot_tolerance" (defaults and ranges as Options).
  static std::unique_ptr<LcpSolver> FromParameters(Parameters& p);

  std::string name() const override { return "murty"; }
  double tolerance() const override { return options_.tolerance; }
  const Options& options() const { return options_; }

 private:
  void DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start, LcpResult& result) const override;
  Options options_;
};

}  // namespace abut::contact
