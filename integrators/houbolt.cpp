#include "integrators/houbolt.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::integrators {

namespace {

// d^order/ds^order of s^m at s.
double monomialDerivative(int m, int order, double s) {
  if (m < order) return 0.0;
  double c = 1.0;
  for (int i = 0; i < order; ++i) c *= static_cast<double>(m - i);
  return c * std::pow(s, m - order);
}

}  // namespace

// Weights of p'(t_{n+1}) and p''(t_{n+1}) for the cubic p fixed by the known data
// and u_{n+1}. In s = (t - t_{n+1})/dt the conditions read A c = d with
// A_jm = L_j(s^m); p'(t_{n+1}) = c_1/dt and p''(t_{n+1}) = 2 c_2/dt^2, so the
// weights are the rows e_1^T A^-1 and 2 e_2^T A^-1, rescaled by the datum's
// derivative order (datum x of order k appears in d as dt^k x).
Houbolt::Weights Houbolt::weightsFor(double dt) const {
  Weights w;
  const int phase = steps_ >= 2 ? 2 : steps_;
  if (steps_ == 0) {
    w.known = {{{t0_, 0, &u_[0]}, {t0_, 1, &v0_}, {t0_, 2, &a0_}}};
  } else if (steps_ == 1) {
    w.known = {{{t_[1], 0, &u_[1]}, {t_[1], 1, &v0_}, {t_[0], 0, &u_[0]}}};
  } else {
    w.known = {{{t_[2], 0, &u_[2]}, {t_[1], 0, &u_[1]}, {t_[0], 0, &u_[0]}}};
  }
  const double h1 = phase >= 1 ? t_[0] - t_[1] : 0.0, h2 = phase >= 2 ? t_[1] - t_[2] : 0.0;
  const double same = 1e-9 * dt;  // round-off of t ~ 1e6 dt is 2e-10 dt; real step changes are >= 1e-3 dt
  if (memo_.phase == phase && memo_.dt == dt && std::abs(memo_.h1 - h1) <= same && std::abs(memo_.h2 - h2) <= same) {
    Weights out = memo_.weights;
    out.known = w.known;
    return out;
  }
  const double t_next = t_[0] + dt;
  Eigen::Matrix4d A;
  for (int j = 0; j < 4; ++j) {
    const bool unknown = j == 3;
    const double s = unknown ? 0.0 : (w.known[j].t - t_next) / dt;
    const int order = unknown ? 0 : w.known[j].order;
    for (int m = 0; m < 4; ++m) A(j, m) = monomialDerivative(m, order, s);
  }
  const Eigen::FullPivLU<Eigen::Matrix4d> lu(A);
  if (!lu.isInvertible())
    throw NumericalError(fmt::format("houbolt: coincident times in the interpolating cubic at t = {:.9g} s "
                                     "(step {} of size {:.3g} s)",
                                     t_next, steps_ + 1, dt));
  const Eigen::Matrix4d Ainv = lu.inverse();
  for (int j = 0; j < 3; ++j) {
    const double scale = std::pow(dt, w.known[j].order);
    w.w1[j] = Ainv(1, j) * scale / dt;
    w.w2[j] = 2.0 * Ainv(2, j) * scale / (dt * dt);
  }
  w.a1 = Ainv(1, 3) / dt;
  w.a0 = 2.0 * Ainv(2, 3) / (dt * dt);
  memo_ = {phase, dt, h1, h2, w};
  return w;
}

void Houbolt::DoStart(const Vector&) {
  steps_ = 0;
  predictor_ready_ = false;
  t0_ = state_.t;
  v0_ = state_.v;
  a0_ = state_.a;
  t_ = {state_.t, state_.t, state_.t, state_.t};
  u_ = {state_.u, state_.u, state_.u, state_.u};
}

EffectiveCoefficients Houbolt::doCoefficients(double dt) const {
  const Weights w = weightsFor(dt);
  return {w.a0, w.a1};
}

void Houbolt::DoFormEffectiveLoad(double dt, const Vector& f_next, Vector& rhs) const {
  const Weights w = weightsFor(dt);
  mass_part_.setZero(f_next.size());
  damp_part_.setZero(f_next.size());
  for (std::size_t j = 0; j < w.known.size(); ++j) {
    mass_part_ += w.w2[j] * (*w.known[j].x);
    damp_part_ += w.w1[j] * (*w.known[j].x);
  }
  rhs = f_next;
  rhs.noalias() -= (*system().M) * mass_part_;
  AddDampingTimes(-1.0, damp_part_, rhs);
}

void Houbolt::DoCommit(double dt, const Vector& u_next, const Vector&) {
  const Weights w = weightsFor(dt);
  // v and a are formed in place (same size every step: no allocation); the
  // history they read (u_, v0_, a0_) is distinct from state_.
  state_.v = w.a1 * u_next;
  state_.a = w.a0 * u_next;
  for (std::size_t j = 0; j < w.known.size(); ++j) {
    state_.v += w.w1[j] * (*w.known[j].x);
    state_.a += w.w2[j] * (*w.known[j].x);
  }
  std::swap(u_[3], u_[2]);  // the oldest buffer is reused for u_{n+1}
  std::swap(u_[2], u_[1]);
  std::swap(u_[1], u_[0]);
  u_[0] = u_next;
  t_[3] = t_[2];
  t_[2] = t_[1];
  t_[1] = t_[0];
  t_[0] += dt;
  state_.u = u_next;
  ++steps_;
  predictor_ready_ = true;
}

// Milne's device (header): e = C_c / (C_c + C_p) (u_c - u_p), u_p the previous step's
// cubic at t_{n+1}, both constants from the actual nodes.
void Houbolt::DoFormLocalErrorEstimate(double dt, const Vector& u_next, Vector& e) const {
  if (!predictor_ready_) {
    e.setZero();
    return;
  }
  const double t_next = t_[0] + dt;
  // The previous step's cubic: the data it interpolated (t_[0], u_[0] = u_n is its new point).
  std::array<Datum, 4> data;
  if (steps_ == 1) {
    data = {{{t0_, 0, &u_[1]}, {t0_, 1, &v0_}, {t0_, 2, &a0_}, {t_[0], 0, &u_[0]}}};
  } else if (steps_ == 2) {
    data = {{{t0_, 0, &u_[2]}, {t0_, 1, &v0_}, {t_[1], 0, &u_[1]}, {t_[0], 0, &u_[0]}}};
  } else {
    data = {{{t_[3], 0, &u_[3]}, {t_[2], 0, &u_[2]}, {t_[1], 0, &u_[1]}, {t_[0], 0, &u_[0]}}};
  }
  // The predictor's weights depend only on the phase, dt and the past step sizes: kept
  // and reused like weightsFor's (a constant step repeats them).
  const int phase = std::min(steps_, 3);
  const double h1 = t_[0] - t_[1], h2 = phase >= 2 ? t_[1] - t_[2] : 0.0, h3 = phase >= 3 ? t_[2] - t_[3] : 0.0;
  const double same = 1e-9 * dt;
  if (!(predictor_memo_.phase == phase && predictor_memo_.dt == dt && std::abs(predictor_memo_.h1 - h1) <= same &&
        std::abs(predictor_memo_.h2 - h2) <= same && std::abs(predictor_memo_.h3 - h3) <= same)) {
    Eigen::Matrix4d A;
    double c_p = 1.0;
    for (int j = 0; j < 4; ++j) {
      const double s = (data[j].t - t_next) / dt;
      for (int m = 0; m < 4; ++m) A(j, m) = monomialDerivative(m, data[j].order, s);
      c_p *= t_next - data[j].t;
    }
    const Eigen::FullPivLU<Eigen::Matrix4d> lu(A);
    if (!lu.isInvertible())
      throw NumericalError(fmt::format("houbolt: coincident times in the predictor cubic at t = {:.9g} s", t_next));
    const Eigen::Matrix4d Ainv = lu.inverse();
    predictor_memo_ = {phase, dt, h1, h2, h3, {}, c_p};
    // u_p = c_0 of the cubic in s = (t - t_{n+1})/dt: row 0 of A^-1 on d_j = dt^order x_j.
    for (int j = 0; j < 4; ++j) predictor_memo_.weights[j] = Ainv(0, j) * std::pow(dt, data[j].order);
  }
  const double c_p = predictor_memo_.c_p;
  Vector& difference = e;
  Vector& rounding = rounding_;
  difference = u_next;
  rounding = u_next.cwiseAbs();
  for (int j = 0; j < 4; ++j) {
    const double weight = predictor_memo_.weights[j];
    difference -= weight * (*data[j].x);
    rounding += std::abs(weight) * data[j].x->cwiseAbs();
  }
  // u_c - u_p is a fourth difference of the data: its part below the rounding of its
  // terms (and of the solve that gave u_c) is noise, not truncation error. Left in,
  // it would hold the controller on its lowest rungs (the criterion |e| <= tol V h^2 / T
  // shrinks as h^2 while the noise does not); so each component is reduced by
  // kRoundOff eps (|u_c| + sum_j |w_j x_j|), kRoundOff = 8 (a margin over the rounding of the sum and the solve).
  constexpr double kRoundOff = 8.0;
  rounding *= kRoundOff * std::numeric_limits<double>::epsilon();
  for (Eigen::Index i = 0; i < difference.size(); ++i) {
    const double magnitude = std::max(0.0, std::abs(difference(i)) - rounding(i));
    difference(i) = std::copysign(magnitude, difference(i));
  }
  const Weights w = weightsFor(dt);
  const double d1 = t_next - w.known[0].t, d2 = t_next - w.known[1].t, d3 = t_next - w.known[2].t;
  const double c_c = 2.0 * (d1 * d2 + d1 * d3 + d2 * d3) / w.a0;
  difference *= c_c / (c_c + c_p);
}

void Houbolt::DoFormVelocityAt(double dt, const Vector& u_next, Vector& v) const {
  const Weights w = weightsFor(dt);
  v = w.a1 * u_next;
  for (std::size_t j = 0; j < w.known.size(); ++j) v += w.w1[j] * (*w.known[j].x);
}

Matrix Houbolt::doHistory() const {
  Matrix h(state_.u.size(), 3);
  if (steps_ >= 2) {
    h << u_[0], u_[1], u_[2];
  } else {
    // Before the regular formula applies the state is not (u_n, u_{n-1}, u_{n-2});
    // report u_n in every column (documented: use SetHistory to define it).
    h << u_[0], u_[0], u_[0];
  }
  return h;
}

void Houbolt::DoSetHistory(const Matrix& h, double dt_past) {
  for (int j = 0; j < 3; ++j) {
    u_[j] = h.col(j);
    t_[j] = state_.t - j * dt_past;
  }
  u_[3] = u_[2];  // not known: the estimate waits for the next step (predictor_ready_)
  t_[3] = state_.t - 3 * dt_past;
  steps_ = 2;
  predictor_ready_ = false;
  // v, a at t_n from the quadratic through the three points (BDF2-like, O(dt^2)).
  state_.u = u_[0];
  state_.v = (3.0 * u_[0] - 4.0 * u_[1] + u_[2]) / (2.0 * dt_past);
  state_.a = (u_[0] - 2.0 * u_[1] + u_[2]) / (dt_past * dt_past);
}

}  // namespace abut::integrators
