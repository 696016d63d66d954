#pragma once
// Linear complementarity problem LCP(M, q):
//
//     find v >= 0  with  w = M v + q >= 0  and  v^T w = 0.
//
// (The paper writes v >= 0, D v + d <= 0, v^T (D v + d) = 0: M = -D, q = -d.)
// LCP(M, q) has exactly one solution for every q iff M is a P-matrix (all
// principal minors positive); the interface LCPs of abut are P when the
// structure is stable (DESIGN.md section 2). Solvers see only (M, q): they know
// nothing of structures (as Drake's contact solvers).
//
// Units: those of the caller (v and w are in whatever units M and q imply); all
// tolerances are relative, scaled by (1 + ||q||_inf).
//
// Non-virtual interface: Solve() checks the inputs (M square, q of matching size,
// all values finite: else InputError), calls the private DoSolve(), then validates
// the answer itself: w = M v + q and the residual are recomputed from the original
// data, and a claimed kSolved is kept only if v is finite and
//     max_i |min(v_i, w_i)| <= tolerance() * (1 + ||q||_inf),
// otherwise it becomes kInaccurate. So a non-finite or wrong v is never reported
// as solved, whatever a solver does.
//
// Implementations (one header each): EnumerationSolver (lcp_enumeration_solver.hpp),
// LemkeSolver (lcp_lemke_solver.hpp), MurtyPivotingSolver (lcp_murty_pivoting_solver.hpp),
// BlockPrincipalPivotingSolver (lcp_block_principal_pivoting_solver.hpp), ProjectedGaussSeidelSolver
// (lcp_projected_gauss_seidel_solver.hpp); makeLcpSolver() (lcp_solver_registry.hpp) builds one by name.
// Reference: R. W. Cottle, J.-S. Pang, R. E. Stone, The Linear Complementarity
// Problem, SIAM 2009 (CPS); K. G. Murty, Linear Complementarity, Linear and
// Nonlinear Programming, 1988.
#include <string>
#include <vector>

#include "lib/core/parameters.hpp"
#include "lib/core/types.hpp"

namespace abut::contact {

enum class [[nodiscard]] LcpStatus {
  kSolved,           // complementarity residual within tolerance
  kRayTermination,   // Lemke: secondary ray; no solution found (often none exists)
  kNoConvergence,    // iterative method hit its iteration limit
  kSingularPivot,    // a pivot was numerically singular (degenerate / ill-posed)
  kNotPMatrix,       // the method needs a P-matrix and detected that M is not one
  kInfeasible,       // proven: LCP(M, q) has no solution (e.g. no v >= 0 with M v + q >= 0,
                     // or enumeration of every complementary basis found none)
  kTooLarge,         // the problem is beyond this method's size limit (enumeration)
  kInaccurate,       // the method finished, but its v failed Solve()'s residual check
                     // (or was not finite): rounding on an ill-conditioned M
};

const char* toString(LcpStatus status);

struct LcpResult {
  LcpStatus status = LcpStatus::kNoConvergence;
  Vector v;                 // the complementary variable (size n); valid when solved
  Vector w;                 // M v + q
  double residual = 0.0;    // max_i |min(v_i, w_i)|
  int iterations = 0;       // pivots or sweeps
  std::vector<bool> active; // v_i > 0 (basic) at the end: the warm start for the next solve
  [[nodiscard]] bool solved() const { return status == LcpStatus::kSolved; }
};

// max_i |min(v_i, (M v + q)_i)|: zero exactly at a solution (v >= 0, w >= 0 included,
// since a negative entry makes min negative). NaN if v is not finite.
double complementarityResidual(const Matrix& M, const Vector& q, const Vector& v);
// The same from v and w = M v + q already formed.
double complementarityResidual(const Vector& v, const Vector& w);

// The validation every answer goes through (LcpSolver::Solve() after DoSolve(),
// the active-set cache of contact/active_set_cache.hpp, the fallback chain of
// contact/lcp_fallback_chain.hpp): recomputes result.w = M v + q and
// result.residual from the original data, sets result.active to v_i > 0, and
// keeps a claimed kSolved only if v is finite and
//     residual <= tolerance * (1 + ||q||_inf),
// else it becomes kInaccurate. Sizes must match (internal invariant).
void ValidateLcpSolution(const Matrix& M, const Vector& q, double tolerance, LcpResult& result);

class LcpSolver {
 public:
  virtual ~LcpSolver() = default;

  // Solves LCP(M, q). `warm_start`, if non-empty (size n), is a guess of the set
  // {i : v_i > 0}, typically the previous step's; solvers that cannot use it ignore it.
  LcpResult Solve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start = {}) const;

  // The same into `result`, reusing its storage: with the solvers' thread-local
  // workspaces, repeated solves of the same size allocate nothing.
  void Solve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start, LcpResult& result) const;

  virtual std::string name() const = 0;

  // Relative residual tolerance used by Solve()'s final check (see above).
  virtual double tolerance() const = 0;

 private:
  // Called with valid inputs and `result` holding v, w (size n, contents
  // unspecified) and active (size n). Sets result.status, result.v,
  // result.iterations; w, residual and active are recomputed by Solve() after.
  virtual void DoSolve(const Matrix& M, const Vector& q, const std::vector<bool>& warm_start,
                       LcpResult& result) const = 0;
};

}  // namespace abut::contact
