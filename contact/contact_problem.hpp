#pragma once
// ContactProblem: the per-step linear complementarity problem of an Interface in
// the law multipliers only (DESIGN.md section 2, eq. (3)).
//
// Given by the caller for the step to t_{n+1} (the integrator's effective system
// K_hat u = F_hat - B r, B of contact/interface.hpp):
//   z_hat = B^T u_hat,  u_hat = K_hat^-1 F_hat   free interface kinematics [m]
//   W     = B^T K_hat^-1 B                       interface compliance [m/kN], symmetric PSD,
//                                                numColumns x numColumns (kept while dt is constant)
// Solve() finds the forces r and the end-of-step kinematics
//   z = z_hat - W r;   the caller then sets u_{n+1} = u_hat - Phi r, Phi = K_hat^-1 B.
//
// The LCP (variables v >= 0, w = M v + q >= 0, v^T w = 0), per pair j in the LCP
// (d = z_N - g; K_j kinks d_0 = 0 < d_1 < ... with slope changes k_i):
//
//  normal, one variable per kink, in CHAIN form:
//     lambda_0 >= 0  _|_  lambda_0 - d                         >= 0   (lambda_0 = max(0, d))
//     lambda_i >= 0  _|_  lambda_i - lambda_{i-1} + (d_i - d_{i-1}) >= 0   (= max(0, d - d_i))
//     p = sum_i k_i lambda_i
//   This is equivalent to DESIGN.md's lambda_i _|_ lambda_i - (d - d_i) (by
//   induction, max(0, max(0, d - d_{i-1}) - (d_i - d_{i-1})) = max(0, d - d_i)),
//   but its matrix has the right uniqueness property: for one pair with
//   compliance w, the principal minors of the normal block are 1 (subsets without
//   lambda_0) and 1 + w S_r (S_r = k_0 + ... + k_r the segment slopes): it is a
//   P-matrix iff 1 + w S_r > 0 for every segment, i.e. 1 - w k_s > 0 for the
//   softening slope k_s: exactly the paper's stability criterion. In DESIGN.md's
//   form M = I + w 1 k^T whose {1} minor is 1 + w k_1 = 1 - w (k_0 + k_s): it is
//   NOT a P-matrix as soon as the contact is stiffer than the structure
//   (w k_0 >= 1 - w k_s), although the solution is still unique for the q that occur.
//
//  tangential (Coulomb, materials/tangential_law.hpp; pairs with f > 0), one
//  variable per polygon face e_k (n_t = 1: e = +1, -1, i.e. s+ and s-):
//     sigma_k >= 0  _|_  h f p - e_k^T q_T >= 0,    slip s = s_n + sum_k e_k sigma_k
//   and q_T eliminated through the stick equations of all frictional pairs at once,
//     (C_T + W_TT) q_T = z_hat_T - W_TN p - s_n - E sigma,   C_T = diag(1/k_T)
//   (DESIGN.md's (I + k_T W_TT) q_T = k_T (...) multiplied by 1/k_T). Rigid stick is
//   C_T = 0: q_T is then the free multiplier of the mixed LCP {z_T = s_n + E sigma},
//   eliminated by the same equations (W_TT must then be nonsingular on the rigid
//   rows, else NumericalError). Pairs with f = 0 have q_T = 0 and no rows.
//
//  contact damping (law with c_n > 0; the caller gives the rate map
//  zdot_{n+1} = a1 z_{n+1} + zdot_offset of its integrator): for a damped pair the
//  normal force is a variable mu (in place of sum k lambda) with
//     mu >= 0  _|_  mu - (sum_i k_i lambda_i + c_n zdot_N) >= 0   (mu = max(0, p_el + c_n zdot_N)),
//  the lambda rows unchanged (they now see the total force through z_N). It applies
//  only to pairs whose elastic force p_el(d) is positive at the END of the step,
//  found by a finite active-set iteration: (1) solve without damping; (2) damp the
//  pairs with c_n > 0 and p_el(d) > 0 and re-solve; (3) a damped pair that ends with
//  p_el(d) = 0 (it left the loaded range: opened, or passed the fracture point) but
//  mu > 0 loses its damping, re-solve; repeat (3) (damping only ever removed: at
//  most #pairs + 2 solves). Consequences, documented rather than hidden: a pair that
//  closes within the step with an approach speed so high that damping alone would
//  repel it (the exact implicit law is set-valued at d = 0 there) gets its elastic
//  force only for that step; no damping force ever acts at d <= 0 or past fracture.
//  Damping is OFF in the reference scenes.
//
//  tension (a law with allowsTension(), the classical Kelvin-Voigt of
//  materials/normal_law_kelvin_voigt.hpp, and c_n > 0): the dashpot may pull, so
//  such a pair's force is NOT complementary to anything while it penetrates:
//     d > 0 at the end of the step:  p = S_0 d + c_n zdot_N, of either sign (mu free),
//     d <= 0:                        p = 0,
//  with S_0 the law's slope (one kink at 0: a linear spring; InputError otherwise;
//  frictionless, contact/interface.hpp). An ENGAGED pair (d > 0) is a mixed-LCP row
//  with a free multiplier, eliminated exactly like rigid stick's free q_T: with
//  zdot_N = a1 z_N + o its equality is z_N = C_N p + g_N, C_N = 1 / (S_0 + c_n a1),
//  g_N = C_N (S_0 g - c_n o), and it joins the stick equations
//     (C_X + W_XX) r_X = z_hat_X - o_X - W_X,rest p_rest - E sigma      (X: q_T and engaged p)
//  (contact/lcp_builder.hpp); it has no LCP variable (an LCP of order 0 when only
//  engaged pairs are in contact). A pair not engaged is an ordinary undamped pair
//  (its lambda rows), which gives p = 0 when it ends with d <= 0. The engaged set
//  comes from a finite active-set iteration: (1) engage the pairs in contact at the
//  last commit and solve; (2) release every engaged pair that ends with d <= 0,
//  engage every other pair (not released in this step) that ends with d > 0, and
//  re-solve while the set changes. A pair enters at most once and leaves at most
//  once per step, so the step takes at most 2 x #tension pairs + 1 solves (a bound
//  checked: NumericalError, never silently). Starting from the committed contacts
//  matters at separation: the pull keeps d > 0 longer than the elastic force alone
//  would, so a pair in contact is tried engaged first. The set-valued case is the
//  same as for damping: a pair that closes within the step so fast that its engaged
//  dashpot pushes it out again (d <= 0 engaged, d > 0 not) is released and gets its
//  elastic force only for that step. Each re-solve is the whole screened (and, for
//  the other pairs, damped) solve. Event location: the normal event function of the
//  kink d_0 = 0 is phi = d (lib/analysis/contact_coupling.hpp), so the step control
//  ends the contact at the d = 0 crossing (for the no-tension law the contact ends
//  where the total force vanishes, with d > 0 still). Pairs without tension never
//  enter this iteration (no cost for them).
//
// Scaling: the mu variables and the friction rows are divided by the pair's
// stiffness scale max_r |S_r|, so every variable and row is a length, and the
// whole LCP by the largest |q_i|, so that the solvers' relative tolerances are
// meaningful. This scales rows and columns by positive diagonals: solutions and
// the P-property are unchanged.
//
// Pre-screening ("only pairs that can be active enter"): an exact iterative
// inclusion. The LCP starts with the pairs whose free approach penetrates
// (z_hat_N - g > 0) or that were in contact at the last commit; after each solve
// every excluded pair's end-of-step penetration d = z_hat_N - g - (W r)_N is
// checked, and pairs with d > 0 are added and the LCP solved again. At the end
// every excluded pair has d <= 0 with r = 0, which satisfies all its rows
// (lambda = 0: w_0 = -d >= 0, w_i = d_i - d_{i-1} > 0; p = 0 gives q_T = 0 and
// the slip follows z_T, w = 0 on every face): the reduced solution IS a solution
// of the full LCP, so when the full LCP's forces are unique (P normal block) the
// reduced LCP gives exactly the full forces; no active pair is ever excluded. At
// most #pairs + 1 solves; pairs only enter. Broken pairs (fracture memory) never
// enter: they carry r = 0.
//
// Uniqueness diagnostics (Options::check_p_matrix): before each solve, the normal
// block of M (the lambda and mu rows and columns) is tested for the P-property by
// isPMatrix (contact/p_matrix.hpp): exactly (every principal minor > 0) when its
// order is <= Options::p_exact_max, else by sufficient tests, reported kUnknown
// if they fail (logged at debug level; no error). A block proven P is cached: while
// dt and the active pairs stay the same it is not tested again. With friction the whole M is never a P-matrix (the
// {s+, s-} minor of a pair is 0: the split of the slip is not unique where the
// forces are), so only the normal block is tested: that is the paper's criterion,
// exact for frictionless pairs and for sticking ones (the block includes the stick
// elimination); the uniqueness of frictional slip (small f) is not diagnosed. When
// the block is not P, the pair blamed is the one of the failing principal minor
// with the smallest margin 1 + w S_r over its segments (w = W_NN,jj, its diagonal
// compliance; S_r < 0 the softening slopes, i.e. 1 - w k_s); NotPMatrixError(time,
// pair, ...) is thrown unless Options::continue_on_non_p (then a warning is
// logged through abut::log() and the solver's answer used). The error carries
// its data as fields (lib/core/errors.hpp NotPMatrixInfo: the pairs of the
// failing minor by id and name, the criterion 1 - w k_s, w, k_s, the time) and,
// for an LCP of order <= Options::fallback.enumeration_max_order, the case of
// this step found by enumeration: no solution, several, or one
// (contact/uniqueness_check.hpp).
//
// Solving (contact/lcp_fallback_chain.hpp): the active set of the last solution
// first (below), then the configured solver, then -- when it fails and
// Options::fallback.enabled (default) -- the other pivoting methods and complete
// enumeration; every answer passes the same validation (ValidateLcpSolution).
// Result::rescues counts the LCPs a fallback solved. When nothing solves it,
// LcpNotSolvedError (a DivergenceError) names the order, the pairs in the LCP by
// name and every method's status; lib/transient_analysis.hpp may then split
// the step.
//
// State: Solve() always starts from the laws' COMMITTED state and leaves the
// end-of-step values in their trial state (penetration for fracture memory, slip);
// Commit() accepts them, Revert() drops them. Solving again before Commit()
// (event location, step halving) simply overwrites the trial.
//
// Cost: the part of the LCP that depends only on W, the pairs in the LCP and
// their laws' committed forms (M, the stick elimination's LU factor, the
// P-matrix verdict) is cached and reused while they are unchanged (a bitwise
// comparison of those inputs every step, O(nF^2 + n)); each step then only forms
// q (the free kinematics and the committed slips) and solves. The solve first
// tries the active set of the last solution (Options::reuse_active_set): with the
// LU of its principal block cached too, a step that stays on the same contact
// segments and stick/slip faces costs one small triangular solve and the check
// of w = M v + q; it is accepted only when it solves the LCP, so the answer is a
// solution exactly as the solver's would be (the same one when M is P). All
// storage is kept in the problem: steady-state steps allocate nothing.
//
// Per step, the transient analysis calls:
//   auto res = problem.Solve(t_{n+1}, B^T u_hat, W, solver [, &rate]);
//   u_{n+1} = u_hat - Phi res.r;   ... compare res.status with problem.committedStatus() ...
//   problem.Commit();  (or problem.Revert() and re-solve a shorter step)
//
// Pieces (one concept per file): contact/lcp_builder.hpp assembles the LCP from
// the pairs' and laws' contributions, contact/active_set_cache.hpp tries the
// last active set, contact/lcp_fallback_chain.hpp solves, contact/
// uniqueness_check.hpp diagnoses, contact/pair_classifier.hpp gives each pair
// its trial state and status.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "contact/interface.hpp"
#include "contact/interface_status.hpp"
#include "contact/lcp_fallback_chain.hpp"
#include "contact/lcp_solver.hpp"
#include "contact/uniqueness_check.hpp"
#include "lib/core/types.hpp"

namespace abut::contact {

class ContactProblem {
 public:
  struct Options {
    bool screen_pairs = true;        // exact iterative inclusion (above); false: every unbroken pair enters
    bool check_p_matrix = true;      // test each LCP's normal block for the P-property
    bool continue_on_non_p = false;  // on a non-P block: warn and go on instead of NotPMatrixError
    int p_exact_max = 16;            // largest normal block tested exactly (2^n minors); 0..20
    double status_tolerance = 1e-12;  // [m] a slip increment at most this counts as stick; >= 0
    bool warm_start = true;          // pass the previous active set to the solver
    // Try the last solution's active set first: one solve with the cached LU of its
    // principal block, accepted only if the result satisfies the LCP (v >= 0,
    // w >= 0, v^T w = 0 within the solver's tolerance); else the solver runs.
    bool reuse_active_set = true;
    // After the configured solver: the other pivoting methods, then enumeration up
    // to fallback.enumeration_max_order (also the largest LCP whose non-P case is
    // named by enumeration in NotPMatrixError).
    LcpFallbackChain::Options fallback;
  };

  // zdot_{n+1} = a1 z_{n+1} + zdot_offset (the integrator's velocity formula applied
  // to z = B^T u): a1 [1/s] >= 0, zdot_offset [m/s] of size numColumns.
  struct RateMap {
    double a1 = 0.0;
    Vector zdot_offset;
  };

  struct PairResult {
    double p = 0.0;            // normal force [kN] (elastic + damping), >= 0 up to round-off (< 0: a tension pair pulling)
    Vector q_t;                // tangential force(s) [kN] (size n_t)
    double penetration = 0.0;  // d = z_N - g at t_{n+1} [m]
    Vector z_t;                // tangential relative displacement at t_{n+1} [m]
    Vector slip;               // trial slip [m] (size n_t)
    PairStatus status;
    bool in_lcp = false;        // the pair entered the LCP (else r = 0 for it)
    bool damped = false;        // contact damping acted this step (mu, or an engaged tension pair)
    double stability_margin = 1.0;  // min over softening segments of 1 + W_NN,jj S_r (1 if none)
  };

  struct Result {
    Vector r;                   // forces, B's column order (size numColumns) [kN]
    Vector z;                   // z = z_hat - W r at t_{n+1} [m]
    std::vector<PairResult> pairs;  // per pair, PairId order
    InterfaceStatus status;     // pairs[j].status gathered
    int lcp_size = 0;           // order of the last LCP solved (0: none needed)
    int lcp_solves = 0;         // LCPs solved this step (screening and damping iterations)
    int pairs_in_lcp = 0;
    LcpStatus solver_status = LcpStatus::kSolved;  // of the last LCP
    int iterations = 0;         // solver pivots / sweeps, summed over the LCPs
    int reused_active_sets = 0; // LCPs answered by the last active set (no solver call)
    LcpRescueCounts rescues;    // LCPs solved by a fallback after the configured solver failed
    double residual = 0.0;      // complementarity residual of the last LCP (scaled, see above)
    PMatrixCheck p_matrix = PMatrixCheck::kNotChecked;  // worst over this step's LCPs
    std::optional<int> critical_pair;  // the pair blamed when p_matrix == kNotP
  };

  // The problem of `interface` (not owned; it must outlive the problem, and its
  // pairs must not change while the problem is used).
  explicit ContactProblem(Interface& interface);
  ContactProblem(Interface& interface, const Options& options);
  ~ContactProblem();
  ContactProblem(ContactProblem&&) noexcept;
  ContactProblem& operator=(ContactProblem&&) = delete;
  ContactProblem(const ContactProblem&) = delete;
  ContactProblem& operator=(const ContactProblem&) = delete;

  // One step (see above). Throws InputError for wrong sizes / non-finite inputs / a
  // non-symmetric W (|W - W^T| > 1e-8 max|W|) / a damped law without `rate`;
  // NotPMatrixError (unless continue_on_non_p); LcpNotSolvedError when no method of
  // the fallback chain solves the LCP (the detail names every method's status, the
  // LCP order and its pairs); NumericalError for a singular rigid-stick system. The result is kept in the problem and
  // overwritten by the next Solve() (copy it to keep it).
  [[nodiscard]] const Result& Solve(double time, const Vector& z_hat, const Matrix& W, const LcpSolver& solver,
                                    const RateMap* rate = nullptr);

  // Accept / drop the laws' trial state (slips, fracture) of the last Solve().
  void Commit();
  void Revert();

  // The status at the last commit (all open before the first).
  [[nodiscard]] const InterfaceStatus& committedStatus() const { return committed_status_; }
  [[nodiscard]] const Interface& interface() const { return interface_; }
  [[nodiscard]] const Options& options() const { return options_; }
  // How often the q-independent part of the LCP was assembled (cache misses).
  [[nodiscard]] long structureAssemblies() const;

 private:
  struct Workspace;  // the LCP builder, caches and scratch (contact_problem.cpp)
  // Step parts of Solve(), in order.
  void CheckInputs(double time, const Vector& z_hat, const Matrix& W, const RateMap* rate) const;
  void ResetResult();
  bool SelectPairs(const Vector& z_hat, const RateMap* rate);  // true: a pair has contact damping (without tension)
  void SolveScreened(double time, const Vector& z_hat, const Matrix& W, const LcpSolver& solver, const RateMap* rate);
  void SolveDamped(double time, const Vector& z_hat, const Matrix& W, const LcpSolver& solver, const RateMap* rate);
  void SolveTension(double time, const Vector& z_hat, const Matrix& W, const LcpSolver& solver, const RateMap* rate,
                    bool any_damping);
  void CheckTensionLaw(PairId id) const;
  void FinishPairs(const Matrix& W);
  // Solves the LCP of the pairs flagged in ws.in_lcp (ws.damped: with damping);
  // the global forces go to ws.r.
  void SolveSet(double time, const Vector& z_hat, const Matrix& W, const LcpSolver& solver, const RateMap* rate);
  void CheckUniqueness(double time, const Matrix& W, bool rebuilt);
  void SolveLcp(double time, const LcpSolver& solver);
  void SetWarmStart();
  void KeepWarmStart();

  Interface& interface_;
  Options options_;
  InterfaceStatus committed_status_, trial_status_;
  std::vector<std::vector<bool>> warm_;  // per pair: its LCP variables' last active flags (a guess only)
  std::unique_ptr<Workspace> ws_;
  Result result_;
};

}  // namespace abut::contact
