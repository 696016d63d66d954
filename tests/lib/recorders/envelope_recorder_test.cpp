// EnvelopeRecorder: peaks, their times, and a non-finite value that must not vanish.
#include "lib/recorders/envelope_recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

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

}  // namespace envelope_recorder_test
}  // namespace abut::recorders
