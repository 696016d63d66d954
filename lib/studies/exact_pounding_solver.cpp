#include "lib/studies/exact_pounding_solver.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <limits>

#include "lib/core/errors.hpp"

namespace abut::inline studies {

namespace {
using CVector = Eigen::VectorXcd;
using CMatrix = Eigen::MatrixXcd;
}  // namespace

// One phase: the closed set fixed, the solution in closed form from (t0, x0).
struct ExactPoundingSolver::Phase {
  Matrix A;
  CVector X;   // complex amplitude of the harmonic particular solution
  Vector xc;   // constant particular solution (gap preload of closed springs)
  double t0 = 0.0;
  Vector y0;   // x(t0) - x_p(t0)
  std::complex<double> s;
  double shortest_period = 0.0;

  Vector particular(double t) const { return (X * std::exp(s * t)).imag() + xc; }
  Vector state(double t) const { return (A * (t - t0)).exp() * y0 + particular(t); }
};

ExactPoundingSolver::ExactPoundingSolver(Matrix M, Matrix C, Matrix K, Vector iota, std::vector<GapSpring> springs,
                                         std::complex<double> s, std::complex<double> c)
    : M_(std::move(M)), C_(std::move(C)), K_(std::move(K)), iota_(std::move(iota)), springs_(std::move(springs)),
      s_(s), c_(c) {
  const auto n = M_.rows();
  if (M_.cols() != n || C_.rows() != n || C_.cols() != n || K_.rows() != n || K_.cols() != n || iota_.size() != n)
    throw InputError("<api>", "ExactPoundingSolver matrices", std::to_string(n), "square M, C, K and iota of one size");
  for (std::size_t j = 0; j < springs_.size(); ++j) {
    if (springs_[j].b.size() != n)
      throw InputError("<api>", fmt::format("springs[{}].b", j), std::to_string(springs_[j].b.size()),
                       fmt::format("a vector of size {}", n));
    if (!(springs_[j].k > 0.0))
      throw InputError("<api>", fmt::format("springs[{}].k", j), std::to_string(springs_[j].k), "k > 0");
  }
}

ExactPoundingSolver ExactPoundingSolver::decayingSine(Matrix M, Matrix C, Matrix K, Vector iota,
                                                      std::vector<GapSpring> springs, double u0, double decay,
                                                      double omega) {
  // u_g = Im(u0 e^{s t}) with s = -decay + i omega, so a_g = Im(u0 s^2 e^{s t}).
  const std::complex<double> s(-decay, omega);
  return ExactPoundingSolver(std::move(M), std::move(C), std::move(K), std::move(iota), std::move(springs), s,
                             u0 * s * s);
}

template <class Visitor>
void ExactPoundingSolver::Integrate(const ExactPoundingOptions& options, Visitor&& visit) const {
  if (!(options.samples_per_period >= 8))
    throw InputError("<api>", "samples_per_period", std::to_string(options.samples_per_period), ">= 8");
  const int n = static_cast<int>(M_.rows());
  const int m = static_cast<int>(springs_.size());
  const Eigen::PartialPivLU<Matrix> Mlu(M_);
  const Matrix Minv_C = Mlu.solve(C_);
  std::vector<bool> closed(m, false);
  for (int j = 0; j < m; ++j) closed[j] = springs_[j].gap < 0.0;  // pre-compressed at rest

  auto make_phase = [&](double t0, const Vector& x0) {
    Phase p;
    Matrix KS = K_;
    Vector preload = Vector::Zero(n);
    for (int j = 0; j < m; ++j)
      if (closed[j]) {
        KS += springs_[j].k * springs_[j].b * springs_[j].b.transpose();
        preload += springs_[j].k * springs_[j].gap * springs_[j].b;
      }
    p.A = Matrix::Zero(2 * n, 2 * n);
    p.A.topRightCorner(n, n).setIdentity();
    p.A.bottomLeftCorner(n, n) = -Mlu.solve(KS);
    p.A.bottomRightCorner(n, n) = -Minv_C;
    CVector bg = CVector::Zero(2 * n);
    bg.tail(n) = -c_ * iota_.cast<std::complex<double>>();
    p.s = s_;
    p.X = (s_ * CMatrix::Identity(2 * n, 2 * n) - p.A.cast<std::complex<double>>()).partialPivLu().solve(bg);
    Vector bc = Vector::Zero(2 * n);
    bc.tail(n) = Mlu.solve(preload);
    p.xc = -p.A.partialPivLu().solve(bc);
    const Eigen::EigenSolver<Matrix> es(p.A, false);
    const double wmax = es.eigenvalues().cwiseAbs().maxCoeff();
    p.shortest_period = 2.0 * M_PI / std::max(wmax, std::abs(s_));
    p.t0 = t0;
    p.y0 = x0 - p.particular(t0);
    return p;
  };

  auto approach = [&](const Vector& x, int j) { return springs_[j].b.dot(x.head(n)) - springs_[j].gap; };
  auto rate = [&](const Vector& x, int j) { return springs_[j].b.dot(x.tail(n)); };
  auto polish = [&](auto&& f, double a, double b, double fa, double fb) {
    if (fa == 0.0) return a;
    if (fb == 0.0) return b;
    boost::uintmax_t iters = 200;
    const double tol = options.time_tolerance;
    auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb,
                                               [tol](double lo, double hi) { return hi - lo <= tol; }, iters);
    return 0.5 * (r.first + r.second);
  };

  double t = 0.0;
  Vector x = Vector::Zero(2 * n);
  std::vector<int> just_switched;
  visit.Start(x, closed);
  while (t < options.duration) {
    Phase p = make_phase(t, x);
    const double h = std::min(p.shortest_period / options.samples_per_period, options.duration);
    const Matrix E = (p.A * h).exp();
    Vector y = p.y0;
    double tk = t;
    Vector xk = x;
    bool switched = false;
    while (tk < options.duration && !switched) {
      double tn = tk + h;
      Vector yn = E * y;
      if (tn > options.duration) {
        tn = options.duration;
        yn = (p.A * (tn - p.t0)).exp() * p.y0;
      }
      const Vector xn = yn + p.particular(tn);
      // Earliest spring event in (tk, tn].
      double t_event = std::numeric_limits<double>::infinity();
      int j_event = -1;
      for (int j = 0; j < m; ++j) {
        const double dk = approach(xk, j), dn = approach(xn, j);
        const bool fresh = tk == t && std::find(just_switched.begin(), just_switched.end(), j) != just_switched.end();
        const bool viol_k = !fresh && (closed[j] ? dk < 0.0 : dk > 0.0);
        const bool viol_n = closed[j] ? dn < 0.0 : dn > 0.0;
        if (viol_k || !viol_n) continue;
        if (fresh)
          // A spring that switched at tk and violates again by tn is grazing (zero
          // approach rate): the sampling cannot resolve it.
          throw LogicError(fmt::format(
              "ExactPoundingSolver: grazing contact of spring {} at t = {:.9g} s; raise samples_per_period", j, tk));
        auto f = [&](double tau) { return approach(p.state(tau), j); };
        const double root = polish(f, tk, tn, dk, dn);
        if (root < t_event) {
          t_event = root;
          j_event = j;
        }
      }
      const double t_end = j_event >= 0 ? t_event : tn;
      const Vector x_end = j_event >= 0 ? p.state(t_end) : xn;
      // Extremes of |u_i| and of closed-spring forces inside (tk, t_end].
      for (int i = 0; i < n; ++i) {
        const double vk = xk(n + i), ve = x_end(n + i);
        if ((vk > 0.0) != (ve > 0.0)) {
          auto fv = [&](double tau) { return p.state(tau)(n + i); };
          const double tr = polish(fv, tk, t_end, vk, ve);
          visit.DisplacementExtreme(i, tr, p.state(tr)(i));
        }
      }
      for (int j = 0; j < m; ++j) {
        if (!closed[j]) continue;
        const double rk = rate(xk, j), re = rate(x_end, j);
        if (rk > 0.0 && re <= 0.0) {
          auto fr = [&](double tau) { return rate(p.state(tau), j); };
          const double tr = polish(fr, tk, t_end, rk, re);
          visit.ForceExtreme(j, tr, springs_[j].k * std::max(0.0, approach(p.state(tr), j)));
        }
      }
      visit.Interval(p, tk, t_end);
      tk = t_end;
      xk = x_end;
      y = yn;
      if (j_event >= 0) {
        closed[j_event] = !closed[j_event];
        visit.Event(t_event, j_event, closed[j_event], x_end);
        just_switched = {j_event};
        switched = true;
      }
    }
    t = tk;
    x = xk;
    if (!switched) break;
  }
  visit.Finish(t, x);
}

namespace {
struct ResultVisitor {
  ExactPoundingResult& r;
  int n;
  std::vector<double> closed_since;
  void Start(const Vector&, const std::vector<bool>& closed) {
    for (std::size_t j = 0; j < closed.size(); ++j) {
      closed_since.push_back(closed[j] ? 0.0 : -1.0);
      if (closed[j]) r.impacts[j]++;
    }
  }
  void DisplacementExtreme(int i, double t, double u) {
    if (std::abs(u) > r.peak_abs_u(i)) {
      r.peak_abs_u(i) = std::abs(u);
      r.peak_abs_u_time(i) = t;
    }
  }
  void ForceExtreme(int j, double t, double f) {
    if (f > r.peak_force[j]) {
      r.peak_force[j] = f;
      r.peak_force_time[j] = t;
    }
  }
  template <class P>
  void Interval(const P&, double, double) {}
  void Event(double t, int j, bool closing, const Vector&) {
    r.events.push_back({t, j, closing});
    if (closing) {
      r.impacts[j]++;
      closed_since[j] = t;
    } else {
      r.contact_time[j] += t - closed_since[j];
      closed_since[j] = -1.0;
    }
  }
  void Finish(double t, const Vector& x) {
    for (int i = 0; i < n; ++i) DisplacementExtreme(i, t, x(i));
    for (std::size_t j = 0; j < closed_since.size(); ++j)
      if (closed_since[j] >= 0.0) r.contact_time[j] += t - closed_since[j];
  }
};

struct SampleVisitor {
  const std::vector<double>& times;
  std::vector<Vector>& out;
  std::size_t next = 0;
  void Start(const Vector&, const std::vector<bool>&) {}
  void DisplacementExtreme(int, double, double) {}
  void ForceExtreme(int, double, double) {}
  template <class P>
  void Interval(const P& p, double a, double b) {
    while (next < times.size() && times[next] <= b) {
      if (times[next] >= a) out.push_back(p.state(times[next]));
      ++next;
    }
  }
  void Event(double, int, bool, const Vector&) {}
  void Finish(double, const Vector&) {}
};
}  // namespace

ExactPoundingResult ExactPoundingSolver::Solve(const ExactPoundingOptions& options) const {
  const int n = static_cast<int>(M_.rows());
  const auto m = springs_.size();
  ExactPoundingResult r;
  r.peak_abs_u = Vector::Zero(n);
  r.peak_abs_u_time = Vector::Zero(n);
  r.peak_force.assign(m, 0.0);
  r.peak_force_time.assign(m, 0.0);
  r.impacts.assign(m, 0);
  r.contact_time.assign(m, 0.0);
  ResultVisitor v{r, n, {}};
  Integrate(options, v);
  return r;
}

std::vector<Vector> ExactPoundingSolver::statesAt(const std::vector<double>& times,
                                                  const ExactPoundingOptions& options) const {
  std::vector<Vector> out;
  SampleVisitor v{times, out};
  Integrate(options, v);
  return out;
}

}  // namespace abut::studies
