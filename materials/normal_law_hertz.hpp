#pragma once
// Hertz normal law, linearised:
//
//     p(d) = k_h d^{3/2}            k_h > 0 [kN/m^1.5], d [m], p [kN]
//
// replaced by its secant interpolation through the N + 1 points d_j = j d_max / N,
// j = 0..N (N = `segments`, the accuracy knob), continued beyond d_max with the
// last secant slope (so the law stays monotone and unbounded like Hertz, but
// linear: choose d_max above the largest penetration expected). d^{3/2} is convex,
// so every secant lies above the curve: 0 <= p_N(d) - k_h d^{3/2} on [0, d_max]; the
// largest error is on the first segment, max = (4/27) k_h h^{3/2} at d = 4h/9,
// h = d_max / N (on later segments it is at most (3/32) k_h h^{3/2}): order 3/2 in
// h (tested). Optional damping c_n [kN s/m].
#include <string>

#include "materials/normal_law.hpp"

namespace abut::materials {

class HertzLaw final : public NormalLaw {
 public:
  struct Options {
    int segments = 20;     // N >= 1 (at most 100000)
    double damping = 0.0;  // c_n [kN s/m], >= 0
  };
  // Throws InputError(source, field_prefix + "kh" | "d_max" | "segments" | "damping", ...).
  HertzLaw(double kh, double d_max, const Options& options, const std::string& source = "<api>",
           const std::string& field_prefix = "");
  HertzLaw(double kh, double d_max) : HertzLaw(kh, d_max, Options()) {}

  [[nodiscard]] std::string name() const override { return "hertz"; }
  [[nodiscard]] std::unique_ptr<NormalLaw> clone() const override { return std::make_unique<HertzLaw>(*this); }
  // The law before linearisation: k_h max(d, 0)^{3/2} [kN].
  [[nodiscard]] double exactForce(double d) const;
  [[nodiscard]] double stiffness() const { return kh_; }
  [[nodiscard]] double maxPenetration() const { return d_max_; }

 private:
  [[nodiscard]] const PiecewiseLinearForm& doPiecewise() const override { return form_; }
  [[nodiscard]] double doDampingCoefficient() const override { return options_.damping; }

  double kh_, d_max_;
  Options options_;
  PiecewiseLinearForm form_;
};

}  // namespace abut::materials
