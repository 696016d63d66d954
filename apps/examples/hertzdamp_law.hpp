#pragma once
// The Hertzdamp impact law of Muthukumar and DesRoches (2006), linearised: a
// contact law defined OUTSIDE the library (see hertzdamp_pounding.cpp, which
// registers and uses it, for the formulas).
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "materials/normal_law.hpp"

namespace abut::examples {

using abut::materials::NormalLaw;
using abut::materials::PiecewiseLinearForm;

class HertzdampLaw final : public NormalLaw {
 public:
  struct Parameters {
    double kh;        // Hertz stiffness [kN/m^1.5]
    double d_max;     // range of the linearisation [m]
    int segments;     // N
    double e;         // coefficient of restitution (0, 1]
    double m_eff;     // effective mass of the impact [t]
    double d_design;  // penetration at which the secant stiffness is taken [m]
  };
  explicit HertzdampLaw(const Parameters& p) : p_(p) {
    std::vector<double> d, f;
    for (int j = 0; j <= p.segments; ++j) {
      d.push_back(p.d_max * j / p.segments);
      f.push_back(p.kh * std::pow(d.back(), 1.5));
    }
    const double last = (f[p.segments] - f[p.segments - 1]) / (d[p.segments] - d[p.segments - 1]);
    form_ = PiecewiseLinearForm::fromPoints(d, f, last);
    const double ln_e = std::log(p.e);
    const double xi = -ln_e / std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e);
    c_n_ = 2.0 * xi * std::sqrt(p.kh * std::sqrt(p.d_design) * p.m_eff);
  }
  std::string name() const override { return "hertzdamp"; }
  std::unique_ptr<NormalLaw> clone() const override { return std::make_unique<HertzdampLaw>(*this); }
  double damping() const { return c_n_; }

 private:
  const PiecewiseLinearForm& doPiecewise() const override { return form_; }
  double doDampingCoefficient() const override { return c_n_; }

  Parameters p_;
  PiecewiseLinearForm form_;
  double c_n_ = 0.0;
};

}  // namespace abut::examples
