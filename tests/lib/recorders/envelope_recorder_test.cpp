// EnvelopeRecorder: peaks, their times, a non-finite value that must not vanish, and
// the sparse linear rows (evaluated in one pass) against the quantities' own values.
#include "lib/recorders/envelope_recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "lib/core/errors.hpp"

namespace abut::recorders {
namespace envelope_recorder_test {

// A recorder of one quantity whose value at each sample is taken from `values`.
std::vector<Envelope> envelopesOf(const std::vector<double>& values) {
  std::size_t k = 0;
  EnvelopeRecorder r({ResponseQuantity{"q", "kN", [&](const StepSample&) { return values[k]; }}});
  for (k = 0; k < values.size(); ++k) {
    StepSample s{};
    s.t = 0.1 * static_cast<double>(k);
    r.Record(s);
  }
  return r.envelopes();
}

TEST(EnvelopeRecorder, PeakIsTheLargestMagnitudeAndItsTime) {
  const Envelope e = envelopesOf({0.0, 2.0, -3.0, 1.0})[0];
  EXPECT_EQ(e.peak, 3.0);
  EXPECT_DOUBLE_EQ(e.time, 0.2);
  EXPECT_EQ(e.max, 2.0);
  EXPECT_EQ(e.min, -3.0);
}

TEST(EnvelopeRecorder, ANonFiniteValueBecomesThePeakAndStays) {
  // NaN fails every comparison: it used to leave the envelope untouched, so a run
  // whose forces overflowed reported finite peaks.
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Envelope a = envelopesOf({1.0, nan, 5.0})[0];
  EXPECT_TRUE(std::isnan(a.peak));
  EXPECT_DOUBLE_EQ(a.time, 0.1);
  const Envelope b = envelopesOf({1.0, -inf, nan, 5.0})[0];
  EXPECT_EQ(b.peak, inf);
  EXPECT_DOUBLE_EQ(b.time, 0.1);
}

// The rows of linear(SparseVector) quantities are evaluated by the recorder itself;
// mixed in any order with called quantities, each envelope must be bit for bit that
// of the quantity's own value function.
TEST(EnvelopeRecorder, SparseLinearRowsGiveTheQuantitiesOwnValuesBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-1.0, 1.0);
  const int n = 9;
  std::vector<ResponseQuantity> quantities;
  for (int k = 0; k < 6; ++k) {
    SparseVector row(n);
    for (int i = k % 3; i < n; i += 2 + k % 2) row.insert(i) = x(rng) * 1e3;
    quantities.push_back(ResponseQuantity::linear("lin" + std::to_string(k), "kN", row));
    quantities.push_back({"called" + std::to_string(k), "m", [k](const StepSample& s) { return (*s.u)(k) * 2.0; }});
  }
  quantities.push_back(ResponseQuantity::linear("empty", "kN", SparseVector(n)));
  // The reference: the same quantities stripped of their rows (every one called).
  std::vector<ResponseQuantity> called = quantities;
  for (auto& q : called) q.displacement_row.reset();
  EnvelopeRecorder fast(quantities), reference(called);
  Vector u(n);
  for (int step = 0; step < 200; ++step) {
    for (int i = 0; i < n; ++i) u(i) = x(rng);
    StepSample s{};
    s.t = 0.01 * step;
    s.u = &u;
    fast.Record(s);
    reference.Record(s);
  }
  const auto& a = fast.envelopes();
  const auto& b = reference.envelopes();
  ASSERT_EQ(a.size(), quantities.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, quantities[i].name);
    EXPECT_EQ(a[i].peak, b[i].peak) << a[i].name;
    EXPECT_EQ(a[i].time, b[i].time) << a[i].name;
    EXPECT_EQ(a[i].max, b[i].max) << a[i].name;
    EXPECT_EQ(a[i].min, b[i].min) << a[i].name;
  }
  EXPECT_GT(a[0].peak, 0.0);
  EXPECT_EQ(a.back().peak, 0.0);  // the empty row
}

TEST(EnvelopeRecorder, ADisplacementVectorShorterThanTheRowsIsAnError) {
  SparseVector row(4);
  row.insert(3) = 1.0;
  EnvelopeRecorder r({ResponseQuantity::linear("q", "m", row)});
  const Vector u = Vector::Zero(2);
  StepSample s{};
  s.u = &u;
  EXPECT_THROW(r.Record(s), InputError);
}

}  // namespace envelope_recorder_test
}  // namespace abut::recorders
