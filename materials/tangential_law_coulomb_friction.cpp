#include "materials/tangential_law_coulomb_friction.hpp"

#include <cmath>
#include <numbers>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::materials {

namespace {
int checkedTangents(const CoulombFriction::Options& o, const std::string& source, const std::string& prefix) {
  if (o.tangents != 1 && o.tangents != 2)
    throw InputError(source, prefix + "tangents", fmt::format("{}", o.tangents), "1 (2D) or 2 (3D)");
  return o.tangents;
}
}  // namespace

CoulombFriction::CoulombFriction(const Options& options, const std::string& source, const std::string& field_prefix)
    : TangentialLaw(checkedTangents(options, source, field_prefix)), options_(options) {
  if (!std::isfinite(options.f) || options.f < 0.0)
    throw InputError(source, field_prefix + "f", fmt::format("{}", options.f), "a finite friction coefficient >= 0");
  if (options.stick == Stick::kElastic && (!std::isfinite(options.k_t) || options.k_t <= 0.0))
    throw InputError(source, field_prefix + "kt", fmt::format("{}", options.k_t),
                     "a finite stick stiffness > 0 [kN/m] (or stick = rigid)");
  if (options.tangents == 1) {
    directions_ = Matrix(1, 2);
    directions_ << 1.0, -1.0;
    bound_factor_ = 1.0;
  } else {
    if (options.directions < 3 || options.directions > 720)
      throw InputError(source, field_prefix + "directions", fmt::format("{}", options.directions),
                       "an integer number of friction polygon faces in 3..720");
    const int n = options.directions;
    directions_ = Matrix(2, n);
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * std::numbers::pi * k / n;
      directions_(0, k) = std::cos(a);
      directions_(1, k) = std::sin(a);
    }
    bound_factor_ = std::cos(std::numbers::pi / n);
  }
}

}  // namespace abut::materials
