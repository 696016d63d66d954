#include "integrators/newmark.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::integrators {

std::unique_ptr<TransientIntegrator> Newmark::FromParameters(Parameters& p) {
  Options o;
  o.beta = p.number("beta", o.beta);
  p.Check(o.beta > 0.0 && o.beta <= 0.5, "beta", "a Newmark beta in (0, 0.5]");
  o.gamma = p.number("gamma", o.gamma);
  p.Check(o.gamma >= 0.5 && o.gamma <= 1.0, "gamma", "a Newmark gamma in [0.5, 1]");
  return std::make_unique<Newmark>(o);
}

Newmark::Newmark(const Options& options) : options_(options) {
  if (!(options.beta > 0.0 && options.beta <= 0.5))
    throw InputError("<api>", "Newmark::Options.beta", fmt::format("{}", options.beta), "a value in (0, 0.5]");
  if (!(options.gamma >= 0.5 && options.gamma <= 1.0))
    throw InputError("<api>", "Newmark::Options.gamma", fmt::format("{}", options.gamma), "a value in [0.5, 1]");
}

std::string Newmark::name() const {
  if (options_.beta == 0.25 && options_.gamma == 0.5) return "newmark";
  if (options_.beta == 1.0 / 6.0 && options_.gamma == 0.5) return "newmark-linear";
  return fmt::format("newmark(beta={:g},gamma={:g})", options_.beta, options_.gamma);
}

void Newmark::DoStart(const Vector&) {}

EffectiveCoefficients Newmark::doCoefficients(double dt) const {
  const double b = options_.beta, g = options_.gamma;
  return {1.0 / (b * dt * dt), g / (b * dt)};
}

void Newmark::DoFormEffectiveLoad(double dt, const Vector& f_next, Vector& rhs) const {
  const double b = options_.beta, g = options_.gamma;
  const auto& [a0, a1] = doCoefficients(dt);
  const Vector& u = state_.u;
  const Vector& v = state_.v;
  const Vector& a = state_.a;
  const bool damped = system().C && system().C->nonZeros() > 0;
  if (const Vector* m = diagonalMass()) {
    // One pass, the same sums as the sparse products below: f + M w (+ C w').
    const Vector* c = diagonalDamping();
    const double bdt = b * dt, ka = 0.5 / b - 1.0, kv = g / b - 1.0, kc = dt * (0.5 * g / b - 1.0);
    rhs.resize(f_next.size());
    for (Eigen::Index i = 0; i < rhs.size(); ++i) {
      double r = f_next[i] + (*m)[i] * (a0 * u[i] + v[i] / bdt + ka * a[i]);
      if (c) r += (*c)[i] * (a1 * u[i] + kv * v[i] + kc * a[i]);
      rhs[i] = r;
    }
    if (!damped || c) return;
  } else {
    work_ = a0 * u + v / (b * dt) + (0.5 / b - 1.0) * a;
    rhs = f_next;
    rhs.noalias() += (*system().M) * work_;
    if (!damped) return;
  }
  work_ = a1 * u + (g / b - 1.0) * v + dt * (0.5 * g / b - 1.0) * a;
  rhs.noalias() += (*system().C) * work_;
}

void Newmark::DoCommit(double dt, const Vector& u_next, const Vector&) {
  const double b = options_.beta, g = options_.gamma;
  work_ = (u_next - state_.u) / (b * dt * dt) - state_.v / (b * dt) - (0.5 / b - 1.0) * state_.a;  // a_{n+1}
  state_.v += dt * ((1.0 - g) * state_.a + g * work_);
  state_.a = work_;
  state_.u = u_next;
}

void Newmark::DoFormVelocityAt(double dt, const Vector& u_next, Vector& v) const {
  const double b = options_.beta, g = options_.gamma;
  // v = v_n + dt ((1 - g) a_n + g a_{n+1}), a_{n+1} as in DoCommit, in one pass.
  v = state_.v + dt * ((1.0 - g) * state_.a +
                       g * ((u_next - state_.u) / (b * dt * dt) - state_.v / (b * dt) - (0.5 / b - 1.0) * state_.a));
}

Matrix Newmark::doHistory() const {
  Matrix h(state_.u.size(), 3);
  h << state_.u, state_.v, state_.a;
  return h;
}

void Newmark::DoSetHistory(const Matrix& h, double) {
  state_.u = h.col(0);
  state_.v = h.col(1);
  state_.a = h.col(2);
}

// Zienkiewicz & Xie (1991): u_{n+1} - u(t_{n+1}) = (beta - 1/6) dt^3 u''' + O(dt^4), and
// a_{n+1} - a_n = dt u''' + O(dt^2). It vanishes for beta = 1/6 (the error is then
// O(dt^4)): no estimate there.
bool Newmark::doEstimatesLocalError() const { return std::abs(options_.beta - 1.0 / 6.0) > 1e-3; }

void Newmark::DoFormLocalErrorEstimate(double dt, const Vector& u_next, Vector& e) const {
  const double b = options_.beta;
  // e = dt^2 (beta - 1/6) (a_{n+1} - a_n), a_{n+1} as in DoCommit, in one pass.
  e = (dt * dt * (b - 1.0 / 6.0)) *
      ((u_next - state_.u) / (b * dt * dt) - state_.v / (b * dt) - (0.5 / b - 1.0) * state_.a - state_.a);
}

}  // namespace abut::integrators
