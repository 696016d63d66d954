#include "lib/ground/response_spectrum.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace abut::inline ground {

namespace {

using Real = long double;
using Matrix2 = std::array<std::array<Real, 2>, 2>;

Matrix2 product(const Matrix2& x, const Matrix2& y) {
  Matrix2 z{};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) z[i][j] = x[i][0] * y[0][j] + x[i][1] * y[1][j];
  return z;
}

// The state after tau of the closed-form solution (the file comment of the header).
std::array<Real, 2> closedFormState(Real omega, Real zeta, Real tau, Real u0, Real v0, Real a0, Real a1) {
  const Real wd = omega * std::sqrt(1.0L - zeta * zeta);
  const Real s = (a1 - a0) / tau;
  const Real q = -s / (omega * omega);
  const Real p = -a0 / (omega * omega) + 2.0L * zeta * s / (omega * omega * omega);
  const Real c0 = u0 - p;
  const Real d0 = (v0 + zeta * omega * c0 - q) / wd;
  const Real e = std::exp(-zeta * omega * tau), c = std::cos(wd * tau), sn = std::sin(wd * tau);
  const Real u = e * (c0 * c + d0 * sn) + p + q * tau;
  const Real v = e * ((wd * d0 - zeta * omega * c0) * c - (wd * c0 + zeta * omega * d0) * sn) + q;
  return {u, v};
}

// Peak tracking over one substep: the state at its start and end, and the loads.
struct Oscillator {
  double omega, zeta;
  double peak = 0.0;

  // The state after tau from (u0, v0) under the load linear from a0 (at 0) with slope s.
  std::array<double, 2> stateAt(double u0, double v0, double a0, double s, double tau) const {
    const SdofStep k = sdofStep(omega, zeta, tau);
    const double a_tau = a0 + s * tau;
    return {k.a11 * u0 + k.a12 * v0 + k.b11 * a0 + k.b12 * a_tau, k.a21 * u0 + k.a22 * v0 + k.b21 * a0 + k.b22 * a_tau};
  }

  // The extremum of u inside (0, h) where u' changes sign (safeguarded Newton on u' = 0).
  void Refine(double u0, double v0, double a0, double a1, double h, double v1) {
    const double s = (a1 - a0) / h;
    double lo = 0.0, hi = h;
    double v_lo = v0;
    double tau = h * v0 / (v0 - v1);  // the secant's zero
    double u = u0;
    for (int it = 0; it < 60; ++it) {
      const auto [u_t, v_t] = stateAt(u0, v0, a0, s, tau);
      u = u_t;
      if (v_t == 0.0) break;
      if ((v_t > 0.0) == (v_lo > 0.0)) {
        lo = tau;
        v_lo = v_t;
      } else {
        hi = tau;
      }
      const double acc = -(a0 + s * tau) - 2.0 * zeta * omega * v_t - omega * omega * u_t;
      double next = acc != 0.0 ? tau - v_t / acc : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - tau) <= 1e-15 * h || hi - lo <= 1e-15 * h) break;
      tau = next;
    }
    peak = std::max(peak, std::abs(u));
  }
};

}  // namespace

SdofStep sdofStepClosedForm(double omega, double zeta, double h) {
  if (!(h > 0.0)) return {};
  const Real w = omega, z = zeta, t = h;
  const auto u0 = closedFormState(w, z, t, 1, 0, 0, 0), v0 = closedFormState(w, z, t, 0, 1, 0, 0);
  const auto a0 = closedFormState(w, z, t, 0, 0, 1, 0), a1 = closedFormState(w, z, t, 0, 0, 0, 1);
  return {static_cast<double>(u0[0]), static_cast<double>(v0[0]), static_cast<double>(u0[1]),
          static_cast<double>(v0[1]), static_cast<double>(a0[0]), static_cast<double>(a1[0]),
          static_cast<double>(a0[1]), static_cast<double>(a1[1])};
}

SdofStep sdofStep(double omega, double zeta, double h) {
  if (!(h > 0.0)) return {};
  if (omega * h > 1.0) return sdofStepClosedForm(omega, zeta, h);
  // In y = (omega u, u') the system matrix is omega [[0, 1], [-1, -2 zeta]]; with
  // Z = h times it: y(h) = exp(Z) y0 - h (phi1 - phi2)(Z) e2 a_i - h phi2(Z) e2 a_{i+1}.
  const Real wh = static_cast<Real>(omega) * h;
  const Matrix2 z_matrix{{{0.0L, wh}, {-wh, -2.0L * zeta * wh}}};
  Matrix2 power{{{1.0L, 0.0L}, {0.0L, 1.0L}}};  // Z^k
  Matrix2 e{}, phi1{}, phi2{};
  Real factorial = 1.0L;  // k!
  for (int k = 0; k < 40; ++k) {
    const Real f1 = factorial * (k + 1), f2 = f1 * (k + 2);
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        e[i][j] += power[i][j] / factorial;
        phi1[i][j] += power[i][j] / f1;
        phi2[i][j] += power[i][j] / f2;
      }
    power = product(power, z_matrix);
    factorial = f1;
  }
  const Real w = omega, t = h;
  SdofStep s;
  s.a11 = static_cast<double>(e[0][0]);
  s.a12 = static_cast<double>(e[0][1] / w);
  s.a21 = static_cast<double>(e[1][0] * w);
  s.a22 = static_cast<double>(e[1][1]);
  s.b11 = static_cast<double>(-t * (phi1[0][1] - phi2[0][1]) / w);
  s.b12 = static_cast<double>(-t * phi2[0][1] / w);
  s.b21 = static_cast<double>(-t * (phi1[1][1] - phi2[1][1]));
  s.b22 = static_cast<double>(-t * phi2[1][1]);
  return s;
}

double peakRelativeDisplacement(const TabulatedAcceleration& record, double period, double damping,
                                const ResponseSpectrumOptions& options) {
  const double omega = 2.0 * std::numbers::pi / period;
  Oscillator osc{omega, damping};
  const auto& t = record.times();
  const auto& a = record.values();
  const double scale = record.scale();
  double u = 0.0, v = 0.0;
  SdofStep k;
  double k_h = -1.0;
  const auto advance = [&](double a0, double a1, double h) {
    if (h != k_h) {
      k = sdofStep(omega, damping, h);
      k_h = h;
    }
    const double u1 = k.a11 * u + k.a12 * v + k.b11 * a0 + k.b12 * a1;
    const double v1 = k.a21 * u + k.a22 * v + k.b21 * a0 + k.b22 * a1;
    if ((v > 0.0 && v1 < 0.0) || (v < 0.0 && v1 > 0.0)) osc.Refine(u, v, a0, a1, h, v1);
    u = u1;
    v = v1;
    osc.peak = std::max(osc.peak, std::abs(u));
  };
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double dt = record.dt() > 0.0 ? record.dt() : t[i + 1] - t[i];
    const int m = std::max(1, static_cast<int>(std::ceil(dt * kSubstepsPerPeriod / period)));
    const double h = dt / m;
    const double a_i = scale * a[i], a_next = scale * a[i + 1];
    double a0 = a_i;
    for (int j = 1; j <= m; ++j) {
      const double a1 = j == m ? a_next : a_i + (a_next - a_i) * (static_cast<double>(j) / m);
      advance(a0, a1, h);
      a0 = a1;
    }
  }
  if (options.free_vibration) {
    // One damped period of free vibration holds the largest excursion after the end.
    const int n = static_cast<int>(std::ceil(kSubstepsPerPeriod / std::sqrt(1.0 - damping * damping))) + 1;
    for (int j = 0; j < n; ++j) advance(0.0, 0.0, period / kSubstepsPerPeriod);
  }
  return osc.peak;
}

double spectralAcceleration(const TabulatedAcceleration& record, double period, double damping,
                            const ResponseSpectrumOptions& options) {
  const double omega = 2.0 * std::numbers::pi / period;
  return omega * omega * peakRelativeDisplacement(record, period, damping, options);
}

double peakGroundAcceleration(const TabulatedAcceleration& record) {
  double peak = 0.0;
  for (double x : record.values()) peak = std::max(peak, std::abs(x));
  return std::abs(record.scale()) * peak;
}

ResponseSpectrum responseSpectrum(const TabulatedAcceleration& record, double damping,
                                  const std::vector<double>& periods, const ResponseSpectrumOptions& options) {
  ResponseSpectrum s;
  s.damping = damping;
  s.periods = periods;
  s.pga = peakGroundAcceleration(record);
  for (double period : periods) {
    const double omega = 2.0 * std::numbers::pi / period;
    const double sd = peakRelativeDisplacement(record, period, damping, options);
    s.Sd.push_back(sd);
    s.Sv.push_back(omega * sd);
    s.Sa.push_back(omega * omega * sd);
  }
  return s;
}

SdofHistory sdofHistory(const TabulatedAcceleration& record, double period, double damping, int substeps) {
  const double omega = 2.0 * std::numbers::pi / period;
  const auto& t = record.times();
  const auto& a = record.values();
  SdofHistory h;
  double u = 0.0, v = 0.0;
  h.t.push_back(t.front());
  h.u.push_back(u);
  h.v.push_back(v);
  const int m = std::max(1, substeps);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double dt = t[i + 1] - t[i];
    const SdofStep k = sdofStep(omega, damping, dt / m);
    const double a_i = record.scale() * a[i], a_next = record.scale() * a[i + 1];
    double a0 = a_i;
    for (int j = 1; j <= m; ++j) {
      const double a1 = j == m ? a_next : a_i + (a_next - a_i) * (static_cast<double>(j) / m);
      const double u1 = k.a11 * u + k.a12 * v + k.b11 * a0 + k.b12 * a1;
      v = k.a21 * u + k.a22 * v + k.b21 * a0 + k.b22 * a1;
      u = u1;
      a0 = a1;
    }
    h.t.push_back(t[i + 1]);
    h.u.push_back(u);
    h.v.push_back(v);
  }
  return h;
}

}  // namespace abut::ground
