// Elastic response spectra (lib/ground/response_spectrum.hpp) against closed forms
// (a step, a ramp, a half-sine pulse), the exactness of the Nigam-Jennings recursion
// for piecewise-linear input whatever the step, and an independent integration of El
// Centro (Boost.Odeint's dopri5 at tolerance 1e-12) at 30 periods from 0.05 to 5 s.
#include "lib/ground/response_spectrum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <vector>

#include "lib/ground/record_scaling.hpp"
#include "lib/io/ground_motion_io.hpp"

namespace abut {
namespace response_spectrum_test {

using std::numbers::pi;

TabulatedAcceleration samples(double dt, std::vector<double> values) {
  return TabulatedAcceleration(dt, std::move(values), {.scale = 1.0, .leading_zero = false, .name = "test"});
}

// A record of n + 1 samples f(i dt).
template <class F>
TabulatedAcceleration sampled(double dt, int n, F f) {
  std::vector<double> v;
  for (int i = 0; i <= n; ++i) v.push_back(f(i * dt));
  return samples(dt, std::move(v));
}

TabulatedAcceleration elCentro() {
  return *ReadAt2(std::string(ABUT_SHARED_DIR) + "/ground-motions/elCentro.AT2");
}

constexpr ResponseSpectrumOptions kRecordOnly{.free_vibration = false};

// ------------------------------------------------------------------ closed forms

TEST(ResponseSpectrum, UndampedStepPeaksAtTwiceTheStaticDisplacement) {
  const double a = 3.0;
  for (double period : {0.1, 0.37, 1.0, 2.5}) {
    const double omega = 2 * pi / period;
    // Constant a over ten periods; the peak 2 a / omega^2 comes every period.
    const auto record = sampled(0.01, static_cast<int>(std::ceil(10 * period / 0.01)), [&](double) { return a; });
    const double sd = peakRelativeDisplacement(record, period, 0.0, kRecordOnly);
    EXPECT_NEAR(sd, 2 * a / (omega * omega), 1e-12 * sd) << "T = " << period;
  }
}

TEST(ResponseSpectrum, DampedStepPeaksAtTheFirstOvershoot) {
  const double a = -1.5;
  for (double zeta : {0.02, 0.05, 0.2, 0.5}) {
    for (double period : {0.05, 0.3, 1.7}) {
      const double omega = 2 * pi / period;
      const auto record = sampled(0.02, static_cast<int>(std::ceil(5 * period / 0.02)) + 2, [&](double) { return a; });
      const double expected = std::abs(a) / (omega * omega) * (1 + std::exp(-zeta * pi / std::sqrt(1 - zeta * zeta)));
      EXPECT_NEAR(peakRelativeDisplacement(record, period, zeta, kRecordOnly), expected, 1e-12 * expected)
          << "zeta = " << zeta << ", T = " << period;
      const double sa = spectralAcceleration(record, period, zeta, kRecordOnly);
      EXPECT_NEAR(sa, omega * omega * expected, 1e-12 * sa);
    }
  }
}

// A rectangular pulse of length td, undamped: after it the amplitude is
// 2 a / omega^2 |sin(pi td / T)| (Chopra, Dynamics of Structures, 4.7), also the
// peak for td < T / 2 (the free vibration is larger than the response during it).
TEST(ResponseSpectrum, FreeVibrationAfterTheRecordIsFollowed) {
  const double a = 2.0, period = 1.0, omega = 2 * pi / period;
  for (double td : {0.1, 0.2, 0.3}) {
    const auto record = sampled(0.01, static_cast<int>(std::lround(td / 0.01)), [&](double) { return a; });
    const double after = 2 * a / (omega * omega) * std::abs(std::sin(pi * td / period));
    const double during = a / (omega * omega) * (1 - std::cos(omega * td));
    EXPECT_NEAR(peakRelativeDisplacement(record, period, 0.0), after, 1e-12 * after) << td;
    EXPECT_NEAR(peakRelativeDisplacement(record, period, 0.0, kRecordOnly), during, 1e-12 * after) << td;
  }
}

// a_g = r t: u = -r / omega^2 (t - 2 zeta / omega) + e^{-zeta omega t} (C cos + D sin) with
// u(0) = u'(0) = 0.
TEST(ResponseSpectrum, RampMatchesTheClosedForm) {
  const double r = 0.8;
  for (double zeta : {0.0, 0.05, 0.3}) {
    for (double period : {0.2, 1.3}) {
      const double omega = 2 * pi / period, wd = omega * std::sqrt(1 - zeta * zeta);
      const double p = 2 * zeta * r / (omega * omega * omega), q = -r / (omega * omega);
      const double c = -p, d = (zeta * omega * c - q) / wd;
      const auto exact = [&](double t) {
        return std::exp(-zeta * omega * t) * (c * std::cos(wd * t) + d * std::sin(wd * t)) + p + q * t;
      };
      const auto record = sampled(0.01, 400, [&](double t) { return r * t; });
      const SdofHistory h = sdofHistory(record, period, zeta, 1);
      double worst = 0.0, scale = 0.0;
      for (std::size_t i = 0; i < h.t.size(); ++i) {
        worst = std::max(worst, std::abs(h.u[i] - exact(h.t[i])));
        scale = std::max(scale, std::abs(exact(h.t[i])));
      }
      EXPECT_LT(worst, 1e-12 * scale) << "zeta = " << zeta << ", T = " << period;
      // u' = -r/omega^2 (1 - ...) keeps its sign when undamped: the peak is at the end.
      if (zeta == 0.0) {
        const double sd = peakRelativeDisplacement(record, period, zeta, kRecordOnly);
        EXPECT_NEAR(sd, std::abs(exact(4.0)), 1e-12 * sd);
      }
    }
  }
}

// The undamped response to a_g = A sin(pi t / td), 0 <= t <= td (Chopra 4.8): during the
// pulse u = -A / omega^2 / (1 - beta^2) (sin(wp t) - beta sin(omega t)), beta = wp / omega,
// wp = pi / td; afterwards free vibration of amplitude sqrt(u^2 + (u'/omega)^2) at td.
double halfSinePeak(double amplitude, double td, double period) {
  const double omega = 2 * pi / period, wp = pi / td, beta = wp / omega;
  const double k = -amplitude / (omega * omega) / (1 - beta * beta);
  const auto u = [&](double t) { return k * (std::sin(wp * t) - beta * std::sin(omega * t)); };
  const auto v = [&](double t) { return k * wp * (std::cos(wp * t) - std::cos(omega * t)); };
  double peak = std::hypot(u(td), v(td) / omega);
  // The peak during the pulse: on a fine grid, then refined where u' changes sign.
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    double lo = td * i / n, hi = td * (i + 1) / n;
    peak = std::max(peak, std::abs(u(hi)));
    if ((v(lo) > 0) == (v(hi) > 0)) continue;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((v(mid) > 0) == (v(lo) > 0) ? lo : hi) = mid;
    }
    peak = std::max(peak, std::abs(u(0.5 * (lo + hi))));
  }
  return peak;
}

TEST(ResponseSpectrum, HalfSinePulseConvergesToTheClosedFormAtSecondOrder) {
  const double amplitude = 4.0, td = 0.5;
  double worst = 0.0;  // error times n^2
  for (double period : {0.125, 0.4, 0.7, 1.5, 3.0}) {
    double previous_error = 0.0;
    for (int n : {200, 400, 800}) {
      const auto record = sampled(td / n, n, [&](double t) { return amplitude * std::sin(pi * t / td); });
      const double exact = halfSinePeak(amplitude, td, period);
      const double error = std::abs(peakRelativeDisplacement(record, period, 0.0) - exact) / exact;
      // The record is the sine's chords: an O(dt^2) approximation of the pulse.
      EXPECT_LT(error, 2.0 / (static_cast<double>(n) * n)) << "T = " << period << ", n = " << n;
      if (previous_error > 1e-12) {
        EXPECT_NEAR(previous_error / error, 4.0, 0.3) << "T = " << period << ", n = " << n;
      }
      worst = std::max(worst, error * n * n);
      previous_error = error;
    }
  }
  RecordProperty("worst_error_times_n2", std::to_string(worst));
}

// ------------------------------------------------------------------ exactness

TEST(ResponseSpectrum, CoefficientSeriesMatchesTheClosedForm) {
  for (double zeta : {0.0, 0.05, 0.7}) {
    for (double wh : {0.05, 0.3, 1.0}) {
      const double omega = 2 * pi / 0.8, h = wh / omega;
      const SdofStep s = sdofStep(omega, zeta, h), c = sdofStepClosedForm(omega, zeta, h);
      const std::array<std::pair<double, double>, 8> pairs = {{{s.a11, c.a11}, {s.a12, c.a12}, {s.a21, c.a21},
                                                               {s.a22, c.a22}, {s.b11, c.b11}, {s.b12, c.b12},
                                                               {s.b21, c.b21}, {s.b22, c.b22}}};
      for (const auto& [x, y] : pairs) EXPECT_NEAR(x, y, 1e-13 * std::abs(y) + 1e-300) << zeta << " " << wh;
    }
  }
}

// The recursion reproduces the closed-form solution for any step: cutting every record
// step into 2, 7 or 50 substeps (the same piecewise-linear input) changes the response
// at the samples by round-off only, and so does a record resampled at dt/3.
TEST(ResponseSpectrum, RecursionIsExactWhateverTheStep) {
  const TabulatedAcceleration record = elCentro();
  double largest = 0.0;  // relative to max |u|
  for (double zeta : {0.0, 0.05}) {
    for (double period : {0.05, 0.5, 5.0}) {
      const SdofHistory one = sdofHistory(record, period, zeta, 1);
      double scale = 0.0;
      for (double u : one.u) scale = std::max(scale, std::abs(u));
      for (int m : {2, 7, 50}) {
        const SdofHistory many = sdofHistory(record, period, zeta, m);
        double worst = 0.0;
        for (std::size_t i = 0; i < one.u.size(); ++i) worst = std::max(worst, std::abs(many.u[i] - one.u[i]));
        EXPECT_LT(worst, 1e-11 * scale) << "zeta = " << zeta << ", T = " << period << ", m = " << m;
        largest = std::max(largest, worst / scale);
      }
    }
  }
  // The same record sampled three times as often (its chords' own points).
  std::vector<double> fine;
  const auto& v = record.values();
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
    for (int j = 0; j < 3; ++j) fine.push_back(v[i] + (v[i + 1] - v[i]) * j / 3.0);
  fine.push_back(v.back());
  const TabulatedAcceleration resampled(record.dt() / 3, fine, {.scale = record.scale(), .name = "fine"});
  double resampled_worst = 0.0;
  for (double period : {0.05, 0.3, 1.0, 4.0}) {
    const double sd = peakRelativeDisplacement(record, period, 0.05);
    EXPECT_NEAR(peakRelativeDisplacement(resampled, period, 0.05), sd, 1e-11 * sd) << period;
    resampled_worst = std::max(resampled_worst, std::abs(peakRelativeDisplacement(resampled, period, 0.05) - sd) / sd);
  }
  RecordProperty("substeps_worst", fmt::format("{:.3e}", largest));
  RecordProperty("resampled_worst", fmt::format("{:.3e}", resampled_worst));
}

// ------------------------------------------------------------------ independent integration

// The oscillator integrated by dopri5 (relative and absolute tolerance 1e-12 [m, m/s]),
// one record interval at a time (a_g is smooth inside one); its peak from the cubic
// Hermite interpolant of (u, u') between the stepper's points where u' changes sign.
double dopri5Peak(const TabulatedAcceleration& record, double period, double zeta) {
  namespace odeint = boost::numeric::odeint;
  using State = std::array<double, 2>;
  const double omega = 2 * pi / period;
  const auto& t = record.times();
  double peak = 0.0;
  State x{0.0, 0.0};
  double t_prev = t.front();
  State x_prev = x;
  const auto observe = [&](const State& s, double time) {
    peak = std::max(peak, std::abs(s[0]));
    const double h = time - t_prev;
    if (h > 0 && ((x_prev[1] > 0) != (s[1] > 0))) {
      // Hermite cubic u(r), r in [0, 1]: find u'(r) = 0 by bisection.
      const auto du = [&](double r) {
        const double h00 = 6 * r * r - 6 * r, h10 = 3 * r * r - 4 * r + 1, h01 = -h00, h11 = 3 * r * r - 2 * r;
        return h00 * x_prev[0] + h10 * h * x_prev[1] + h01 * s[0] + h11 * h * s[1];
      };
      double lo = 0, hi = 1;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((du(mid) > 0) == (du(lo) > 0) ? lo : hi) = mid;
      }
      const double r = 0.5 * (lo + hi);
      const double u = (2 * r * r * r - 3 * r * r + 1) * x_prev[0] + (r * r * r - 2 * r * r + r) * h * x_prev[1] +
                       (-2 * r * r * r + 3 * r * r) * s[0] + (r * r * r - r * r) * h * s[1];
      peak = std::max(peak, std::abs(u));
    }
    t_prev = time;
    x_prev = s;
  };
  auto stepper = odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<State>());
  const auto run = [&](double a0, double a1, double t0, double t1) {
    const double s = (a1 - a0) / (t1 - t0);
    const auto rhs = [&](const State& y, State& dy, double time) {
      dy[0] = y[1];
      dy[1] = -(a0 + s * (time - t0)) - 2 * zeta * omega * y[1] - omega * omega * y[0];
    };
    odeint::integrate_adaptive(stepper, rhs, x, t0, t1, std::min(t1 - t0, period / 50), observe);
  };
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    run(record.scale() * record.values()[i], record.scale() * record.values()[i + 1], t[i], t[i + 1]);
  const double td = period / std::sqrt(1 - zeta * zeta);
  run(0.0, 0.0, t.back(), t.back() + td);
  return peak;
}

TEST(ResponseSpectrum, ElCentroMatchesAnIndependentIntegration) {
  const TabulatedAcceleration record = elCentro();
  std::vector<double> periods;
  for (int k = 0; k < 30; ++k) periods.push_back(0.05 * std::pow(100.0, k / 29.0));
  const ResponseSpectrum s = responseSpectrum(record, 0.05, periods);
  ASSERT_EQ(s.Sd.size(), 30u);
  double worst = 0.0;
  for (std::size_t k = 0; k < periods.size(); ++k) {
    const double reference = dopri5Peak(record, periods[k], 0.05);
    const double error = std::abs(s.Sd[k] - reference) / reference;
    worst = std::max(worst, error);
    // dopri5's local tolerance 1e-12 over ~1e4-1e5 steps, and the Hermite peak's error
    // (h/T)^4 / 384 with h <= T/50: a few 1e-9 of Sd at most.
    EXPECT_LT(error, 1e-8) << "T = " << periods[k] << ": " << s.Sd[k] << " vs " << reference;
    const double omega = 2 * pi / periods[k];
    EXPECT_DOUBLE_EQ(s.Sv[k], omega * s.Sd[k]);
    EXPECT_DOUBLE_EQ(s.Sa[k], omega * omega * s.Sd[k]);
  }
  RecordProperty("worst_relative_error", fmt::format("{:.3e}", worst));
  // PGA of El Centro (Peknold): 0.3194 g in the file.
  double peak = 0.0;
  for (double a : record.values()) peak = std::max(peak, std::abs(a));
  EXPECT_DOUBLE_EQ(s.pga, 9.81 * peak);
  EXPECT_NEAR(s.pga / 9.81, 0.3194, 0.005);
}

// ------------------------------------------------------------------ scaling

TEST(RecordScaling, ScaledRecordHitsItsTarget) {
  const TabulatedAcceleration record = elCentro();
  const ScaledRecord pga = scaledToTarget(record, {.measure = IntensityTarget::Measure::kPga, .value = 3.0});
  EXPECT_NEAR(peakGroundAcceleration(*pga.motion), 3.0, 1e-9 * 3.0);
  EXPECT_NEAR(pga.scaling.achieved, 3.0, 1e-9 * 3.0);
  EXPECT_NEAR(pga.scaling.factor, 3.0 / peakGroundAcceleration(record), 1e-15);
  EXPECT_EQ(pga.motion->dt(), record.dt());
  for (double period : {0.1, 0.5, 2.0}) {
    const IntensityTarget target{.measure = IntensityTarget::Measure::kSa, .value = 5.0, .period = period, .damping = 0.05};
    const ScaledRecord sa = scaledToTarget(record, target);
    EXPECT_NEAR(spectralAcceleration(*sa.motion, period, 0.05), 5.0, 1e-9 * 5.0) << period;
    EXPECT_NEAR(sa.scaling.unscaled * sa.scaling.factor, 5.0, 1e-12);
    EXPECT_NEAR(sa.scaling.pga, sa.scaling.factor * peakGroundAcceleration(record), 1e-12);
  }
}

}  // namespace response_spectrum_test
}  // namespace abut
