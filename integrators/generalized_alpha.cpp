#include "integrators/generalized_alpha.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::integrators {

std::unique_ptr<TransientIntegrator> GeneralizedAlpha::FromParameters(Parameters& p) {
  Options o;
  o.rho_inf = p.number("rho_inf", o.rho_inf);
  p.Check(o.rho_inf >= 0.0 && o.rho_inf <= 1.0, "rho_inf", "a spectral radius at infinity in [0, 1]");
  return std::make_unique<GeneralizedAlpha>(o);
}

GeneralizedAlpha::GeneralizedAlpha(const Options& options) : options_(options) {
  const double r = options.rho_inf;
  if (!(r >= 0.0 && r <= 1.0))
    throw InputError("<api>", "GeneralizedAlpha::Options.rho_inf", fmt::format("{}", r), "a value in [0, 1]");
  am_ = (2.0 * r - 1.0) / (r + 1.0);
  af_ = r / (r + 1.0);
  gamma_ = 0.5 - am_ + af_;
  beta_ = 0.25 * (1.0 - am_ + af_) * (1.0 - am_ + af_);
}

void GeneralizedAlpha::DoStart(const Vector& f0) { f_prev_ = f0; }

EffectiveCoefficients GeneralizedAlpha::doCoefficients(double dt) const {
  const double rm = (1.0 - am_) / (1.0 - af_);
  return {rm / (beta_ * dt * dt), gamma_ / (beta_ * dt)};
}

void GeneralizedAlpha::DoFormEffectiveLoad(double dt, const Vector& f_next, Vector& rhs) const {
  const double b = beta_, g = gamma_;
  const double rm = (1.0 - am_) / (1.0 - af_);
  const double r = af_ / (1.0 - af_);
  const double c0 = 1.0 / (b * dt * dt), c1 = g / (b * dt);
  const Vector& u = state_.u;
  const Vector& v = state_.v;
  const Vector& a = state_.a;
  const SparseMatrix& M = *system().M;
  const SparseMatrix& K = *system().K;
  rhs = f_next;
  if (r != 0.0) {
    rhs += r * f_prev_;
    rhs.noalias() -= r * (K * u);
    AddDampingTimes(-r, v, rhs);
  }
  work_ = rm * (c0 * u + v / (b * dt) + (0.5 / b - 1.0) * a) - (am_ / (1.0 - af_)) * a;
  rhs.noalias() += M * work_;
  if (system().C && system().C->nonZeros() > 0) {
    work_ = c1 * u + (g / b - 1.0) * v + dt * (0.5 * g / b - 1.0) * a;
    rhs.noalias() += (*system().C) * work_;
  }
}

void GeneralizedAlpha::DoCommit(double dt, const Vector& u_next, const Vector& f_next_total) {
  const double b = beta_, g = gamma_;
  work_ = (u_next - state_.u) / (b * dt * dt) - state_.v / (b * dt) - (0.5 / b - 1.0) * state_.a;  // a_{n+1}
  state_.v += dt * ((1.0 - g) * state_.a + g * work_);
  state_.a = work_;
  state_.u = u_next;
  f_prev_ = f_next_total;
}

void GeneralizedAlpha::DoFormVelocityAt(double dt, const Vector& u_next, Vector& v) const {
  const double b = beta_, g = gamma_;
  v = state_.v + dt * ((1.0 - g) * state_.a +
                       g * ((u_next - state_.u) / (b * dt * dt) - state_.v / (b * dt) - (0.5 / b - 1.0) * state_.a));
}

Matrix GeneralizedAlpha::doHistory() const {
  Matrix h(state_.u.size(), 3);
  h << state_.u, state_.v, state_.a;
  return h;
}

void GeneralizedAlpha::DoSetHistory(const Matrix& h, double) {
  state_.u = h.col(0);
  state_.v = h.col(1);
  state_.a = h.col(2);
}

// Zienkiewicz & Xie (1991): u_{n+1} - u(t_{n+1}) = (beta - 1/6) dt^3 u''' + O(dt^4), and
// a_{n+1} - a_n = dt u''' + O(dt^2). It vanishes for beta = 1/6 (the error is then
// O(dt^4)): no estimate there.
bool GeneralizedAlpha::doEstimatesLocalError() const { return std::abs(beta_ - 1.0 / 6.0) > 1e-3; }

void GeneralizedAlpha::DoFormLocalErrorEstimate(double dt, const Vector& u_next, Vector& e) const {
  const double b = beta_;
  // e = dt^2 (beta - 1/6) (a_{n+1} - a_n), a_{n+1} as in DoCommit, in one pass.
  e = (dt * dt * (b - 1.0 / 6.0)) *
      ((u_next - state_.u) / (b * dt * dt) - state_.v / (b * dt) - (0.5 / b - 1.0) * state_.a - state_.a);
}

}  // namespace abut::integrators
