#pragma once
// Implicit time integration of a linear second-order system
//
//     M u'' + C u' + K u = f(t)                                            (1)
//
// (K includes the geometric stiffness G). An integrator turns (1) at t_{n+1} into
//
//     K_hat u_{n+1} = F_hat + f_x,   K_hat = a0 M + a1 C + K                (2)
//
// where F_hat collects everything known from the history and the known load
// f(t_{n+1}); f_x is a force at t_{n+1} unknown when F_hat is formed (the
// interface forces -B r of the contact problem). The coefficients are normalised
// so that K has factor 1 and f_x enters with factor 1 (a scheme such as
// generalized-alpha divides its equation by (1 - alpha_f) to get there).
// After u_{n+1} is known (u_hat corrected by the contact forces), Commit() takes
// it together with the total load f(t_{n+1}) + f_x and updates velocities and
// accelerations and its history.
//
// The analysis never knows which integrator it drives. Integrators see only the
// abstract system (M, C, K), never the Domain.
//
// Call order: Start() once, then per step coefficients(dt), effectiveLoad(dt, f),
// Commit(dt, u, f_total). effectiveLoad and velocityAt have Form... twins that write
// into a caller's vector: the analysis' stepping loop uses them, so that a step
// allocates nothing (for a small system an allocation costs as much as the step). The public functions are non-virtual and check their
// inputs (sizes, dt > 0 and finite, Start() called, u_next finite) before calling
// the private virtual Do...() of the scheme (NVI).
//
// History access (for the amplification matrix of integrators/accuracy.hpp, for
// tests and for restarting a run): history() returns the scheme's own state as
// historySize() column blocks of the system size, e.g. (u_n, v_n, a_n) for
// Newmark and generalized-alpha, (u_n, u_{n-1}, u_{n-2}) for Houbolt; SetHistory()
// overwrites it (past steps of size dt_past where the scheme needs their times).
//
// Units: whatever the system uses consistently (abut: kN, m, s, tonne).
#include <cmath>
#include <memory>
#include <string>

#include "lib/core/parameters.hpp"
#include "lib/core/types.hpp"

namespace abut::integrators {

// The system the integrator advances. Matrices are shared, not copied: the
// caller keeps them alive while the integrator is used.
struct SecondOrderSystem {
  const SparseMatrix* M = nullptr;
  const SparseMatrix* C = nullptr;  // may be an empty (all-zero) matrix
  const SparseMatrix* K = nullptr;  // elastic + geometric stiffness
  int size() const { return static_cast<int>(M->rows()); }
};

struct State {
  double t = 0.0;
  Vector u, v, a;  // displacement, velocity, acceleration relative to the ground
};

// Effective-stiffness coefficients of (2): K_hat = a0 M + a1 C + K.
// Equal coefficients mean an equal K_hat: the analysis caches the factorization by them.
struct EffectiveCoefficients {
  double a0 = 0.0;
  double a1 = 0.0;
  auto operator<=>(const EffectiveCoefficients&) const = default;
};

class TransientIntegrator {
 public:
  virtual ~TransientIntegrator() = default;

  // Sets the initial state at t0 with u(t0), u'(t0) and the load f(t0); the
  // initial acceleration is the consistent one, M a0 = f0 - C v0 - K u0.
  void Start(const SecondOrderSystem& system, double t0, const Vector& u0, const Vector& v0, const Vector& f0);

  // Coefficients of K_hat for the next step of size dt (they may depend on the
  // step history, e.g. Houbolt's start-up and unequal steps).
  EffectiveCoefficients coefficients(double dt) const;

  // F_hat of (2) for the next step of size dt, given the known load f(t_n + dt).
  Vector effectiveLoad(double dt, const Vector& f_next) const;
  // The same into rhs (resized to size()).
  void FormEffectiveLoad(double dt, const Vector& f_next, Vector& rhs) const;

  // Accepts u_{n+1} at t_n + dt with the total load f_next_total = f(t_{n+1}) + f_x.
  void Commit(double dt, const Vector& u_next, const Vector& f_next_total);

  // The velocity u'_{n+1} the scheme would commit for u_{n+1} = u_next after a
  // step of size dt. It is affine in u_next with slope a1 of coefficients(dt):
  // u'_{n+1} = a1 u_next + velocityAt(dt, 0). The contact layer uses it as the
  // rate map of viscous contact damping (zdot = a1 z + B^T velocityAt(dt, 0)).
  Vector velocityAt(double dt, const Vector& u_next) const;
  // The same into v (resized to size()).
  void FormVelocityAt(double dt, const Vector& u_next, Vector& v) const;

  // Local error estimate of a step of size dt that would commit u_{n+1} = u_next:
  // an estimate of u_{n+1} - u(t_n + dt), u the exact solution through the committed
  // state (the a-posteriori estimate of adaptive stepping, TransientOptions
  // kAdaptive). Only schemes with estimatesLocalError() give one; the others throw
  // InputError. Newmark and generalized-alpha: the estimate of Zienkiewicz & Xie
  // (1991) from the change of acceleration, e = dt^2 (beta - 1/6) (a_{n+1} - a_n).
  // Houbolt: Milne's device on its own cubic against the previous step's cubic
  // extrapolated (integrators/houbolt.hpp).
  bool estimatesLocalError() const { return doEstimatesLocalError(); }
  Vector localErrorEstimate(double dt, const Vector& u_next) const;
  // The same into e (resized to size()).
  void FormLocalErrorEstimate(double dt, const Vector& u_next, Vector& e) const;
  // Whether the next step has an estimate (only asked of schemes with
  // estimatesLocalError()): false while a multistep scheme lacks the history its
  // estimate needs (Houbolt's first step after Start() or SetHistory()); the
  // estimate is then zero and the step size must be chosen without it.
  bool localErrorEstimateAvailable() const { return doLocalErrorEstimateAvailable(); }
  // What the adaptive controller weighs the estimate e against
  // (lib/analysis/transient_analysis.hpp): the phase error a step adds to an
  // oscillation of amplitude U and velocity amplitude V = omega U is about
  //   kDisplacement, one-step schemes (Newmark, generalized-alpha): |e| / U (their
  //     velocity error of the step is omega dt times smaller than e / dt; Newmark's
  //     period elongation (omega dt)^2 / 12 per radian is its e = dt^3 u''' / 12 over U);
  //   kVelocity, Houbolt: |e| / (dt V) (its multistep history carries e on as a
  //     lasting velocity error; its period elongation (11/24) (omega dt)^2 per radian
  //     is its e = (11/24) dt^4 u'''' over dt V).
  enum class LocalErrorMeasure { kDisplacement, kVelocity };
  LocalErrorMeasure localErrorMeasure() const { return doLocalErrorMeasure(); }

  const State& state() const { return state_; }
  bool started() const { return started_; }
  virtual std::string name() const = 0;

  // The scheme's own state (see the file comment) as a size() x historySize()
  // matrix whose columns are the state vectors [h_0 h_1 ...].
  int historySize() const { return doHistorySize(); }
  Matrix history() const;
  // Replaces the state by `h` (size() x historySize()); dt_past > 0 is the step
  // size of the past steps (used by Houbolt for the times of u_{n-1}, u_{n-2};
  // it also ends its start-up). The load history (generalized-alpha's f_n) is kept.
  void SetHistory(const Matrix& h, double dt_past);

 protected:
  const SecondOrderSystem& system() const { return system_; }
  // M and C as vectors when they are diagonal (lumped masses, mass-proportional
  // damping), else null: a scheme's effective load is then one fused loop instead
  // of sparse products, whose set-up dominates for a few DOFs. Read at Start().
  const Vector* diagonalMass() const { return m_diagonal_ ? &m_diag_ : nullptr; }
  const Vector* diagonalDamping() const { return c_diagonal_ ? &c_diag_ : nullptr; }
  // y += s C x (nothing when C is empty: 0 x 0 or without entries).
  void AddDampingTimes(double s, const Vector& x, Vector& y) const;
  State state_;

 private:
  virtual void DoStart(const Vector& f0) = 0;
  virtual EffectiveCoefficients doCoefficients(double dt) const = 0;
  // rhs and v arrive with size(); they never alias f_next, u_next or the scheme's state.
  virtual void DoFormEffectiveLoad(double dt, const Vector& f_next, Vector& rhs) const = 0;
  virtual void DoCommit(double dt, const Vector& u_next, const Vector& f_next_total) = 0;
  virtual void DoFormVelocityAt(double dt, const Vector& u_next, Vector& v) const = 0;
  virtual int doHistorySize() const = 0;
  virtual Matrix doHistory() const = 0;
  virtual void DoSetHistory(const Matrix& h, double dt_past) = 0;
  virtual bool doEstimatesLocalError() const { return false; }
  virtual void DoFormLocalErrorEstimate(double dt, const Vector& u_next, Vector& e) const;
  virtual bool doLocalErrorEstimateAvailable() const { return true; }
  virtual LocalErrorMeasure doLocalErrorMeasure() const { return LocalErrorMeasure::kDisplacement; }

  void RequireStarted(const char* where) const;
  // Inline: called several times a step; the messages are built out of line.
  void CheckStep(const char* where, double dt) const {
    if (!(dt > 0.0) || !std::isfinite(dt)) ThrowBadStep(where, dt);
  }
  void CheckVector(const char* where, const char* field, const Vector& x) const {
    if (x.size() != system_.M->rows() || !x.allFinite()) ThrowBadVector(where, field, x);
  }
  [[noreturn]] void ThrowBadStep(const char* where, double dt) const;
  [[noreturn]] void ThrowBadVector(const char* where, const char* field, const Vector& x) const;

  SecondOrderSystem system_;
  bool started_ = false;
  bool has_damping_ = false;
  // C once per step as a dot product per row (modal damping makes the condensed
  // blocks dense; the scattered updates of a column-major product cost more
  // there): through C^T when C is symmetric bit for bit, else a row-major copy
  // (the same sums in the same order as C * x). Read at Start().
  bool c_symmetric_ = false;
  SparseRowMatrix c_rows_;

  bool m_diagonal_ = false, c_diagonal_ = false;
  Vector m_diag_, c_diag_;
};

}  // namespace abut::integrators
