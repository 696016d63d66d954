// ParabolicPeak (lib/recorders/peak_interpolation.hpp) and the interpolated envelope:
// exact on a parabola, third order on a smooth peak (the largest sample: second),
// and no parabola where a quantity may have a kink.
#include "lib/recorders/peak_interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "lib/recorders/envelope_recorder.hpp"

namespace abut::recorders {
namespace peak_interpolation_test {

constexpr double kPi = 3.14159265358979323846;

TEST(ParabolicPeak, IsExactOnAParabolaWithUnevenSteps) {
  // q = 3 - 2 (t - 0.37)^2, sampled at 0.2, 0.45, 0.5.
  auto q = [](double t) { return 3.0 - 2.0 * (t - 0.37) * (t - 0.37); };
  const auto p = ParabolicPeak(0.2, q(0.2), 0.45, q(0.45), 0.5, q(0.5));
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->value, 3.0, 1e-14);
  EXPECT_NEAR(p->time, 0.37, 1e-13);
  // A minimum of a negative quantity, mirrored.
  const auto m = ParabolicPeak(0.2, -q(0.2), 0.45, -q(0.45), 0.5, -q(0.5));
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(m->value, -3.0, 1e-14);
  EXPECT_NEAR(m->time, 0.37, 1e-13);
}

TEST(ParabolicPeak, NoneAcrossAZeroASignChangeOrANonExtremum) {
  EXPECT_FALSE(ParabolicPeak(0.0, 0.0, 1.0, 2.0, 2.0, 1.0));   // a zero neighbour: e.g. an open contact
  EXPECT_FALSE(ParabolicPeak(0.0, -1.0, 1.0, 2.0, 2.0, 1.0));  // a sign change
  EXPECT_FALSE(ParabolicPeak(0.0, 1.0, 1.0, 2.0, 2.0, 3.0));   // rising: no extremum
  EXPECT_FALSE(ParabolicPeak(0.0, 1.0, 1.0, 1.0, 2.0, 1.0));   // flat: the sample is the peak
  EXPECT_FALSE(ParabolicPeak(0.0, 1.0, 0.0, 2.0, 2.0, 1.0));   // a zero-length step
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ParabolicPeak(0.0, 1.0, 1.0, nan, 2.0, 1.0));
  EXPECT_FALSE(ParabolicPeak(0.0, 1.0, nan, 2.0, 2.0, 1.0));
}

// The peak 2.5 of 1.5 + sin(2 pi t / T + phase) sampled every h over 1.2 T (a maximum
// that falls in the first step, with no sample before it, comes again a period later),
// worst over 200 phases: the largest sample misses it by O(h^2), the parabola by O(h^3),
// here O(h^4) (a sine's third derivative vanishes at its peak). Measured orders
// 1.96-2.04 and 3.97-4.03; at h = T/25 the errors are 7.9e-3 and 9.3e-5.
double WorstError(double h, PeakEstimate estimate) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double ph = phase(rng);
    const double period = 0.5;
    EnvelopeRecorder r(
        {ResponseQuantity{"q", "-", [&](const StepSample& s) { return 1.5 + std::sin(2 * kPi * s.t / period + ph); }}},
        estimate);
    for (int i = 0; i * h <= 1.2 * period; ++i) {
      StepSample s{};
      s.t = i * h;
      r.Record(s);
    }
    worst = std::max(worst, std::abs(r.envelopes()[0].peak - 2.5));
  }
  return worst;
}

TEST(PeakInterpolation, ConvergesAtThirdOrderTheLargestSampleAtSecond) {
  // Steps T/25 ... T/200: the observed orders between successive halvings.
  const double T = 0.5;
  for (int n : {25, 50, 100}) {
    const double h = T / n;
    const double sampled = std::log2(WorstError(h, PeakEstimate::kSampled) / WorstError(h / 2, PeakEstimate::kSampled));
    const double interp =
        std::log2(WorstError(h, PeakEstimate::kInterpolated) / WorstError(h / 2, PeakEstimate::kInterpolated));
    EXPECT_NEAR(sampled, 2.0, 0.1) << "n = " << n;
    EXPECT_GT(interp, 2.9) << "n = " << n;
    EXPECT_LT(WorstError(h, PeakEstimate::kInterpolated), 0.1 * WorstError(h, PeakEstimate::kSampled)) << "n = " << n;
  }
}

// q = 2 cos(2 pi t) - 0.5 sampled every 0.1 s from t = 0.03 to 0.73: its minimum
// -2.5 at t = 0.5 falls between the samples 0.43 and 0.53.
Envelope CosineEnvelope(PeakEstimate estimate) {
  EnvelopeRecorder r({ResponseQuantity{"q", "-", [](const StepSample& s) { return 2 * std::cos(2 * kPi * s.t) - 0.5; }}},
                     estimate);
  for (int i = 0; i < 8; ++i) {
    StepSample s{};
    s.t = 0.03 + 0.1 * i;
    r.Record(s);
  }
  return r.envelopes()[0];
}

TEST(PeakInterpolation, TheEnvelopeTakesTheVertexAndItsTime) {
  const Envelope e = CosineEnvelope(PeakEstimate::kInterpolated);
  const double largest_sample = 2.5 - 2 * (1 - std::cos(2 * kPi * 0.03));  // 2.4645 at t = 0.53
  EXPECT_GT(e.peak, largest_sample);
  // The parabola through 0.43, 0.53, 0.63: 2.4969 at t = 0.5006 (the largest sample misses by 0.035).
  EXPECT_NEAR(e.peak, 2.5, 5e-3);
  EXPECT_NEAR(e.time, 0.5, 5e-3);
  EXPECT_EQ(e.min, -e.peak);
  EXPECT_EQ(e.max, 2 * std::cos(2 * kPi * 0.03) - 0.5);  // the first sample: nothing before it to interpolate
}

TEST(PeakInterpolation, SampledKeepsTheLargestSample) {
  const Envelope e = CosineEnvelope(PeakEstimate::kSampled);
  EXPECT_EQ(e.peak, -(2 * std::cos(2 * kPi * 0.53) - 0.5));
  EXPECT_DOUBLE_EQ(e.time, 0.53);
}

// A force that peaks at a corner of its law: it rises at slope 4, then softens at
// slope -1 from the corner at t = 0.5, where a located event puts a sample and the
// pair's status changes (segment 0 -> 1). The parabola through the samples around
// the corner would overshoot the corner's force; with the status change the
// envelope keeps the sample, exact.
TEST(PeakInterpolation, NoParabolaAcrossAContactStatusChange) {
  const auto force = [](double t) { return t <= 0.5 ? 1.0 + 4.0 * (t - 0.5) : 1.0 - (t - 0.5); };
  const auto envelope = [&](bool with_status) {
    EnvelopeRecorder r({ResponseQuantity{"N", "kN", [&](const StepSample& s) { return force(s.t); }}});
    contact::InterfaceStatus status(1);
    for (const double t : {0.3, 0.4, 0.5, 0.6, 0.7}) {
      status[0].normal = contact::NormalState::kContact;
      status[0].segment = t < 0.5 ? 0 : 1;  // the event's sample is the first of segment 1
      StepSample s{};
      s.t = t;
      s.contact_status = with_status ? &status : nullptr;
      r.Record(s);
    }
    return r.envelopes()[0];
  };
  const Envelope kept = envelope(true);
  EXPECT_EQ(kept.peak, 1.0);
  EXPECT_DOUBLE_EQ(kept.time, 0.5);
  EXPECT_NEAR(envelope(false).peak, 1.0225, 1e-12);  // the parabola through 0.4, 0.5, 0.6: 2.25 % over
}

}  // namespace peak_interpolation_test
}  // namespace abut::recorders
