#pragma once
// Coulomb friction (tangential_law.hpp): |q_T| <= f p, stick while inside, slip in
// the direction of q_T on the boundary.
//
//  - n_t = 1 (2D): the interval -f p <= q_T <= f p exactly: directions e = +1, -1
//    (slip+ / slip-), h = 1.
//  - n_t = 2 (3D): the disc |q_T| <= f p replaced by the INSCRIBED regular polygon
//    of n_d faces with normals e_k = (cos a_k, sin a_k), a_k = 2 pi k / n_d, and
//    h = cos(pi / n_d): its vertices lie on the circle, so |q_T| <= f p always and
//    the friction bound is underestimated by at most a factor cos(pi / n_d)
//    (n_d = 8: 7.6 %; n_d = 16: 1.9 %). n_d >= 3 is the accuracy knob.
//  - stick: elastic q_T = k_T (z_T - s) (default) or rigid (z_T = s while sticking).
// Units: k_T kN/m.
#include <string>

#include "materials/tangential_law.hpp"

namespace abut::materials {

class CoulombFriction final : public TangentialLaw {
 public:
  enum class Stick { kElastic, kRigid };
  struct Options {
    double f = 0.0;                 // friction coefficient, finite, >= 0
    Stick stick = Stick::kElastic;  // elastic (needs k_t) or rigid stick
    double k_t = 0.0;               // stick stiffness k_T [kN/m], finite > 0 for elastic stick
    int tangents = 1;               // n_t: 1 or 2
    int directions = 8;             // n_d for tangents = 2: 3..720 (ignored for tangents = 1)
  };
  // Throws InputError(source, field_prefix + "f" | "kt" | "tangents" | "directions", ...).
  explicit CoulombFriction(const Options& options, const std::string& source = "<api>",
                           const std::string& field_prefix = "");

  [[nodiscard]] std::string name() const override { return "coulomb"; }
  [[nodiscard]] std::unique_ptr<TangentialLaw> clone() const override {
    return std::make_unique<CoulombFriction>(*this);
  }
  [[nodiscard]] double coefficient() const override { return options_.f; }
  [[nodiscard]] const Matrix& directions() const override { return directions_; }
  [[nodiscard]] double boundFactor() const override { return bound_factor_; }
  [[nodiscard]] double stickCompliance() const override {
    return options_.stick == Stick::kRigid ? 0.0 : 1.0 / options_.k_t;
  }
  [[nodiscard]] const Options& options() const { return options_; }

 private:
  Options options_;
  Matrix directions_;
  double bound_factor_ = 1.0;
};

}  // namespace abut::materials
