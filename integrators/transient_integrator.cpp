#include "integrators/transient_integrator.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::integrators {

namespace {

// Whether A is diagonal by its stored entries (explicit zeros off the diagonal
// count as entries: the sparse product would add them); its diagonal into d.
bool DiagonalOf(const SparseMatrix& A, Vector& d) {
  d = Vector::Zero(A.rows());
  for (int j = 0; j < A.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
      if (it.row() != j) return false;
      d[j] += it.value();
    }
  return true;
}
std::string where(const TransientIntegrator& self, const char* fn) { return fmt::format("{}::{}", self.name(), fn); }
}  // namespace

void TransientIntegrator::Start(const SecondOrderSystem& system, double t0, const Vector& u0, const Vector& v0,
                                const Vector& f0) {
  const std::string src = "<api>";
  if (system.M == nullptr || system.K == nullptr)
    throw InputError(src, where(*this, "Start") + ".system", "null M or K", "mass and stiffness matrices");
  const Eigen::Index n = system.M->rows();
  if (n == 0 || system.M->cols() != n)
    throw InputError(src, where(*this, "Start") + ".system.M", fmt::format("{}x{}", n, system.M->cols()),
                     "a non-empty square matrix");
  if (system.K->rows() != n || system.K->cols() != n)
    throw InputError(src, where(*this, "Start") + ".system.K",
                     fmt::format("{}x{}", system.K->rows(), system.K->cols()), fmt::format("{}x{}", n, n));
  const bool c_empty = system.C == nullptr || (system.C->rows() == 0 && system.C->cols() == 0);
  if (!c_empty && (system.C->rows() != n || system.C->cols() != n))
    throw InputError(src, where(*this, "Start") + ".system.C",
                     fmt::format("{}x{}", system.C->rows(), system.C->cols()),
                     fmt::format("{}x{} or an empty matrix", n, n));
  if (!std::isfinite(t0)) throw InputError(src, where(*this, "Start") + ".t0", fmt::format("{}", t0), "a finite time");
  system_ = system;
  has_damping_ = !c_empty && system.C->nonZeros() > 0;
  c_rows_ = SparseRowMatrix();
  c_symmetric_ = false;
  if (has_damping_) {
    // Damping matrices are symmetric (lib/model/damping.cpp symmetrizes the modal one):
    // then C x = C^T x, a dot product per column of the stored matrix. Bit for bit,
    // so that a round-off asymmetry (a user's C) takes the row-major copy instead.
    SparseMatrix Ct = system.C->transpose();
    SparseMatrix C = *system.C;
    C.makeCompressed();
    Ct.makeCompressed();
    const auto nnz = static_cast<std::size_t>(C.nonZeros());
    c_symmetric_ = Ct.nonZeros() == C.nonZeros() &&
                   std::equal(C.outerIndexPtr(), C.outerIndexPtr() + C.outerSize() + 1, Ct.outerIndexPtr()) &&
                   std::equal(C.innerIndexPtr(), C.innerIndexPtr() + nnz, Ct.innerIndexPtr()) &&
                   std::equal(C.valuePtr(), C.valuePtr() + nnz, Ct.valuePtr());
    if (!c_symmetric_) c_rows_ = *system.C;
  }
  m_diagonal_ = DiagonalOf(*system.M, m_diag_);
  c_diagonal_ = has_damping_ && DiagonalOf(*system.C, c_diag_);
  CheckVector("Start", "u0", u0);
  CheckVector("Start", "v0", v0);
  CheckVector("Start", "f0", f0);

  // Consistent initial acceleration M a0 = f0 - C v0 - K u0 (done once per run;
  // sparse LU accepts any non-singular M, lumped or consistent).
  Vector rhs = f0 - (*system.K) * u0;
  AddDampingTimes(-1.0, v0, rhs);
  Eigen::SparseLU<SparseMatrix> lu;
  lu.compute(*system.M);
  if (lu.info() != Eigen::Success)
    throw NumericalError(fmt::format("{}: the mass matrix is singular; the initial acceleration "
                                     "M a0 = f0 - C v0 - K u0 has no unique solution (condense massless DOFs)",
                                     where(*this, "Start")));
  const Vector a0 = lu.solve(rhs);
  if (!a0.allFinite())
    throw NumericalError(fmt::format("{}: non-finite initial acceleration", where(*this, "Start")));
  state_.t = t0;
  state_.u = u0;
  state_.v = v0;
  state_.a = a0;
  started_ = true;
  DoStart(f0);
}

EffectiveCoefficients TransientIntegrator::coefficients(double dt) const {
  RequireStarted("coefficients");
  CheckStep("coefficients", dt);
  return doCoefficients(dt);
}

Vector TransientIntegrator::effectiveLoad(double dt, const Vector& f_next) const {
  Vector rhs;
  FormEffectiveLoad(dt, f_next, rhs);
  return rhs;
}

void TransientIntegrator::FormEffectiveLoad(double dt, const Vector& f_next, Vector& rhs) const {
  RequireStarted("effectiveLoad");
  CheckStep("effectiveLoad", dt);
  CheckVector("effectiveLoad", "f_next", f_next);
  rhs.resize(state_.u.size());
  DoFormEffectiveLoad(dt, f_next, rhs);
}

void TransientIntegrator::Commit(double dt, const Vector& u_next, const Vector& f_next_total) {
  RequireStarted("Commit");
  CheckStep("Commit", dt);
  if (u_next.size() != state_.u.size())
    throw InputError("<api>", where(*this, "Commit") + ".u_next", fmt::format("size {}", u_next.size()),
                     fmt::format("size {}", state_.u.size()));
  if (!u_next.allFinite())
    throw DivergenceError(state_.t + dt, fmt::format("{}: the new displacements are not finite", name()));
  CheckVector("Commit", "f_next_total", f_next_total);
  DoCommit(dt, u_next, f_next_total);
  state_.t += dt;
}

Vector TransientIntegrator::velocityAt(double dt, const Vector& u_next) const {
  Vector v;
  FormVelocityAt(dt, u_next, v);
  return v;
}

void TransientIntegrator::FormVelocityAt(double dt, const Vector& u_next, Vector& v) const {
  RequireStarted("velocityAt");
  CheckStep("velocityAt", dt);
  CheckVector("velocityAt", "u_next", u_next);
  v.resize(state_.u.size());
  DoFormVelocityAt(dt, u_next, v);
}

Vector TransientIntegrator::localErrorEstimate(double dt, const Vector& u_next) const {
  Vector e;
  FormLocalErrorEstimate(dt, u_next, e);
  return e;
}

void TransientIntegrator::FormLocalErrorEstimate(double dt, const Vector& u_next, Vector& e) const {
  RequireStarted("localErrorEstimate");
  CheckStep("localErrorEstimate", dt);
  CheckVector("localErrorEstimate", "u_next", u_next);
  if (!doEstimatesLocalError())
    throw InputError("<api>", where(*this, "localErrorEstimate"), name(),
                     "an integrator with a local error estimate (houbolt, newmark with beta != 1/6, generalized-alpha)");
  e.resize(state_.u.size());
  DoFormLocalErrorEstimate(dt, u_next, e);
}

void TransientIntegrator::DoFormLocalErrorEstimate(double, const Vector&, Vector&) const {
  throw InputError("<api>", where(*this, "localErrorEstimate"), name(), "an integrator with a local error estimate");
}

Matrix TransientIntegrator::history() const {
  RequireStarted("history");
  return doHistory();
}

void TransientIntegrator::SetHistory(const Matrix& h, double dt_past) {
  RequireStarted("SetHistory");
  CheckStep("SetHistory", dt_past);
  if (h.rows() != state_.u.size() || h.cols() != doHistorySize())
    throw InputError("<api>", where(*this, "SetHistory") + ".h", fmt::format("{}x{}", h.rows(), h.cols()),
                     fmt::format("{}x{}", state_.u.size(), doHistorySize()));
  if (!h.allFinite())
    throw InputError("<api>", where(*this, "SetHistory") + ".h", "non-finite entries", "finite values");
  DoSetHistory(h, dt_past);
}

void TransientIntegrator::AddDampingTimes(double s, const Vector& x, Vector& y) const {
  if (!has_damping_) return;
  if (c_diagonal_) {
    // The symmetric branch's sums for a diagonal C: y_i += s (c_i x_i).
    for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += s * (c_diag_[i] * x[i]);
  } else if (c_symmetric_) {
    y.noalias() += s * (system_.C->transpose() * x);
  } else {
    y.noalias() += s * (c_rows_ * x);
  }
}

void TransientIntegrator::RequireStarted(const char* fn) const {
  if (!started_)
    throw InputError("<api>", where(*this, fn), "called before Start()", "Start() to be called first");
}

void TransientIntegrator::ThrowBadStep(const char* fn, double dt) const {
  throw InputError("<api>", where(*this, fn) + ".dt", fmt::format("{}", dt), "a finite step size > 0 s");
}

void TransientIntegrator::ThrowBadVector(const char* fn, const char* field, const Vector& x) const {
  const Eigen::Index n = system_.M->rows();
  if (x.size() != n)
    throw InputError("<api>", fmt::format("{}.{}", where(*this, fn), field), fmt::format("size {}", x.size()),
                     fmt::format("size {} (the system size)", n));
  throw InputError("<api>", fmt::format("{}.{}", where(*this, fn), field), "non-finite entries", "finite values");
}

}  // namespace abut::integrators
