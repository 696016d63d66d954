#pragma once
// Shared by the tests of integrators/ and the TransientIntegrator contract
// (transient_integrator_contract.hpp): a small driver that runs a
// TransientIntegrator over a load history (the role TransientAnalysis plays in
// lib/), and the closed-form response of a damped oscillator to the paper's
// exponentially decaying sine ground motion.
#include <Eigen/Cholesky>
#include <complex>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "integrators/transient_integrator.hpp"

namespace abut::integrators::testing {

constexpr double kPi = std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// Long loops (1e5 steps) are shortened under AddressSanitizer (Debug CI run).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif
inline constexpr int kLongRun = kSanitized ? 10000 : 100000;

inline SparseMatrix sparse(const Matrix& dense) { return dense.sparseView(); }

// Owns M, C, K so that the SecondOrderSystem pointers stay valid.
struct OwnedSystem {
  SparseMatrix M, C, K;
  OwnedSystem(const Matrix& m, const Matrix& c, const Matrix& k) : M(sparse(m)), C(sparse(c)), K(sparse(k)) {}
  SecondOrderSystem view() const { return {&M, &C, &K}; }
  int size() const { return static_cast<int>(M.rows()); }
};

inline OwnedSystem sdof(double omega, double zeta, double mass = 1.0) {
  return OwnedSystem(Matrix::Constant(1, 1, mass), Matrix::Constant(1, 1, 2.0 * zeta * omega * mass),
                     Matrix::Constant(1, 1, omega * omega * mass));
}

struct Trajectory {
  std::vector<double> t;
  std::vector<Vector> u, v, a;
};

using Load = std::function<Vector(double)>;

// Runs the steps `steps` from (u0, v0) at t0 = 0 under the known load f(t).
// K_hat is factorised once per distinct coefficient pair (as the analysis does).
inline Trajectory integrate(TransientIntegrator& integ, const OwnedSystem& sys, const Load& f, const Vector& u0,
                            const Vector& v0, const std::vector<double>& steps) {
  Trajectory tr;
  integ.Start(sys.view(), 0.0, u0, v0, f(0.0));
  auto record = [&] {
    tr.t.push_back(integ.state().t);
    tr.u.push_back(integ.state().u);
    tr.v.push_back(integ.state().v);
    tr.a.push_back(integ.state().a);
  };
  record();
  const Matrix M(sys.M), C(sys.C), K(sys.K);
  std::map<EffectiveCoefficients, Eigen::LDLT<Matrix>> cache;
  for (double dt : steps) {
    const EffectiveCoefficients c = integ.coefficients(dt);
    auto it = cache.find(c);
    if (it == cache.end()) it = cache.emplace(c, Eigen::LDLT<Matrix>(c.a0 * M + c.a1 * C + K)).first;
    const double t_next = integ.state().t + dt;
    const Vector f_next = f(t_next);
    const Vector u = it->second.solve(integ.effectiveLoad(dt, f_next));
    integ.Commit(dt, u, f_next);
    record();
  }
  return tr;
}

inline std::vector<double> uniformSteps(double dt, double t_end) {
  const int n = static_cast<int>(std::lround(t_end / dt));
  return std::vector<double>(static_cast<std::size_t>(n), dt);
}

// The paper's ground motion u_g(t) = u0 exp(-b t) sin(w t) = u0 Im(exp(s t)),
// s = -b + i w, so a_g(t) = u0 Im(s^2 exp(s t)).
struct DecayingSine {
  double u0 = 0.010, b = 2.0, w = 4.0 * std::numbers::pi;
  std::complex<double> s() const { return {-b, w}; }
  double acceleration(double t) const { return u0 * (s() * s() * std::exp(s() * t)).imag(); }
};

// Exact response of q'' + 2 zeta omega q' + omega^2 q = -c a_g(t), q(0) = q'(0) = 0.
// Particular solution q_p = Im(X exp(s t)) with X = -c u0 s^2 / (s^2 + 2 zeta omega s + omega^2)
// (substitute: the operator acting on exp(s t) is the characteristic polynomial at s);
// homogeneous part exp(-zeta omega t) (A cos(wd t) + B sin(wd t)), wd = omega sqrt(1 - zeta^2),
// with A = -q_p(0) = -Im X and B = (zeta omega A - q_p'(0)) / wd, q_p'(0) = Im(X s).
// Returns (q, q').
inline std::pair<double, double> exactResponse(const DecayingSine& g, double omega, double zeta, double c, double t) {
  const std::complex<double> s = g.s();
  const std::complex<double> X = -c * g.u0 * s * s / (s * s + 2.0 * zeta * omega * s + omega * omega);
  const double wd = omega * std::sqrt(1.0 - zeta * zeta);
  const double A = -X.imag();
  const double B = (zeta * omega * A - (X * s).imag()) / wd;
  const std::complex<double> e = std::exp(s * t);
  const double decay = std::exp(-zeta * omega * t);
  const double q = (X * e).imag() + decay * (A * std::cos(wd * t) + B * std::sin(wd * t));
  const double qd = (X * s * e).imag() +
                    decay * (-zeta * omega * (A * std::cos(wd * t) + B * std::sin(wd * t)) +
                             wd * (-A * std::sin(wd * t) + B * std::cos(wd * t)));
  return {q, qd};
}

// log2 of successive error ratios (halving dt each time).
inline std::vector<double> orders(const std::vector<double>& errors) {
  std::vector<double> p;
  for (std::size_t i = 1; i < errors.size(); ++i) p.push_back(std::log2(errors[i - 1] / errors[i]));
  return p;
}

}  // namespace abut::integrators::testing
