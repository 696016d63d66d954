#pragma once
// The paper's analytic ground motion (Liolios et al., Fig. 1c):
//
//     u_g(t)   = u0 exp(-b t) sin(w t)                          [m]
//     u_g'(t)  = u0 exp(-b t) (w cos(w t) - b sin(w t))           [m/s]
//     u_g''(t) = u0 exp(-b t) ((b^2 - w^2) sin(w t) - 2 b w cos(w t))  [m/s^2]
//
// defaults u0 = 0.010 m, b = 2 1/s, w = 4 pi rad/s. The acceleration is the
// analytic second derivative (not a finite difference). Note a_g(0) = -2 b w u0
// = -0.16 pi m/s^2 and u_g'(0) = w u0 are not zero: in relative coordinates from
// rest the excitation starts with a step. Defined for all t >= 0 (zero for t < 0);
// duration() is the nominal length of the analysis (default 5 s, when the
// envelope exp(-2 t) has fallen to 4.5e-5).
#include "lib/ground/ground_motion.hpp"

namespace abut::inline ground {

class AnalyticDecayingSine final : public GroundMotion {
 public:
  struct Options {
    double u0 = 0.010;                         // amplitude [m], finite
    double decay = 2.0;                        // b [1/s], >= 0
    double omega = 12.566370614359172;         // w [rad/s] = 4 pi, > 0
    double duration = 5.0;                     // nominal record length [s], > 0
    std::string name = "decaying-sine";
  };

  AnalyticDecayingSine() : AnalyticDecayingSine(Options{}) {}
  explicit AnalyticDecayingSine(const Options& options);
  const Options& options() const { return options_; }

 private:
  double doAcceleration(double t) const override;
  std::optional<double> doDisplacement(double t) const override;
  std::optional<double> doVelocity(double t) const override;
  double doDuration() const override { return options_.duration; }

  Options options_;
};

}  // namespace abut::ground
