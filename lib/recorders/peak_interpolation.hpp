#pragma once
// The peak of a sampled response between its samples.
//
// A recorder sees the response only at the committed steps; the largest sample
// misses the true peak by O(dt^2) when the peak falls between two of them (for an
// oscillation of period T, up to (pi dt / T)^2 / 2 of its amplitude: 1.2e-3 at
// dt = T / 90). The parabola through the three samples around a sampled extremum
// places the peak to O(h^3) (h the larger of the two steps), at no extra state.
#include <optional>

namespace abut::inline recorders {

// How an envelope places its peaks (EnvelopeRecorder, OutputSpec::peaks).
enum class PeakEstimate { kInterpolated, kSampled };

struct InterpolatedPeak {
  double value = 0.0;  // the parabola's vertex value (the same sign as q1)
  double time = 0.0;   // its time, in (t0, t2)
};

// The vertex of the parabola through (t0, q0), (t1, q1), (t2, q2), t0 < t1 < t2,
// when q1 is an extremum of the three (q1 >= q0, q2 > 0 or q1 <= q0, q2 < 0) and
// all three have q1's sign (a sample of zero, e.g. an open contact's force, is
// where a quantity may have a kink: no parabola is drawn across it); otherwise none.
std::optional<InterpolatedPeak> ParabolicPeak(double t0, double q0, double t1, double q1, double t2, double q2);

}  // namespace abut::recorders
