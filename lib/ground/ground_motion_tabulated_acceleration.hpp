#pragma once
// A tabulated ground acceleration: samples (t_i, a_i), i = 0..N-1, interpolated
// linearly between samples,
//
//     a_g(t) = s [a_i + (a_{i+1} - a_i) (t - t_i)/(t_{i+1} - t_i)],  t_i <= t <= t_{i+1},
//
// s the scale factor (e.g. g = 9.81 m/s^2 per g times an amplitude scaling), zero
// before t_0 and after t_{N-1} = duration() (the ground is at rest outside the record).
// Times are strictly increasing; for equally spaced samples t_i = i dt.
//
// Chopra's convention (Dynamics of Structures, App. 6) puts a zero at t = 0 and the
// first recorded value at t = dt: Options::leading_zero prepends it (every later
// sample moves by one step, the duration grows by dt).
//
// Units: t in s, a_g in m/s^2 after scaling (the samples are in whatever unit s
// converts from).
#include <vector>

#include "lib/ground/ground_motion.hpp"

namespace abut::inline ground {

class TabulatedAcceleration final : public GroundMotion {
 public:
  struct Options {
    double scale = 1.0;         // factor to m/s^2 (and amplitude scaling), finite
    bool leading_zero = false;  // prepend a_g = 0 at t = 0 (Chopra's convention)
    std::string name = "tabulated";
  };

  // Equally spaced samples t_i = i dt (before a leading zero is prepended).
  TabulatedAcceleration(double dt, std::vector<double> values, const Options& options);
  // Samples at the given times (strictly increasing, first >= 0). With leading_zero
  // a zero is put at t = 0; if the first time is 0 every sample first moves one
  // (first) interval later.
  TabulatedAcceleration(std::vector<double> times, std::vector<double> values, const Options& options);

  // The samples as stored (after the leading zero, before scaling).
  const std::vector<double>& times() const { return times_; }
  const std::vector<double>& values() const { return values_; }
  std::size_t size() const { return values_.size(); }
  double scale() const { return options_.scale; }
  // The sampling step for equally spaced samples, 0 otherwise.
  double dt() const { return dt_; }

 private:
  double doAcceleration(double t) const override;
  double doDuration() const override { return times_.back(); }
  void Validate() const;

  Options options_;
  std::vector<double> times_, values_;
  double dt_ = 0.0;
};

}  // namespace abut::ground
