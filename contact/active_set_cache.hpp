#pragma once
// ActiveSetCache: "try the last active set first" for a sequence of LCPs with
// the same matrix M and changing q (the time steps of ContactProblem while the
// pairs in the LCP, their laws' committed forms and W stay the same).
//
// With A the support {i : v_i > 0} of the last accepted solution, Try() solves
//     M_AA v_A = -q_A,   v = 0 off A
// with the LU of M_AA (factored once per set, kept while the set is unchanged),
// and accepts v only if v_A >= 0 and the answer then passes
// ValidateLcpSolution() (contact/lcp_solver.hpp) -- the same residual and
// complementarity check every solver's answer goes through -- with the
// solver's tolerance. An accepted answer is therefore a solution of LCP(M, q)
// exactly as a solver's would be (the same one when M is a P-matrix); a
// steady step then costs one triangular solve and one product.
//
// A (numerically) singular M_AA (reciprocal condition <= 1e-12) forgets the set.
// Invalidate() when M changes; Remember() after every solver answer.
#include <vector>

#include <Eigen/LU>

#include "contact/lcp_solver.hpp"
#include "lib/core/types.hpp"

namespace abut::contact {

class ActiveSetCache {
 public:
  // M changed: the set (and the LU of M_AA) no longer applies.
  void Invalidate() { valid_ = lu_ready_ = false; }
  [[nodiscard]] bool valid() const { return valid_; }

  // Remembers the support of a solved `sol` (its LU is refactored only when the
  // set changed). An unsolved result is ignored.
  void Remember(const LcpResult& sol);

  // The remembered set applied to LCP(M, q); true: `sol` holds a validated
  // solution (status kSolved, iterations 0, active = the set A).
  [[nodiscard]] bool Try(const Matrix& M, const Vector& q, double tolerance, LcpResult& sol);

 private:
  std::vector<int> set_;
  bool valid_ = false, lu_ready_ = false;
  Matrix M_AA_;
  Eigen::PartialPivLU<Matrix> lu_;
  Vector q_A_, v_A_;
};

}  // namespace abut::contact
