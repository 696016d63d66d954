#include "lib/ground/ground_motion.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::inline ground {

void GroundMotion::CheckTime(const char* what, double t) const {
  if (!std::isfinite(t))
    throw InputError("<api>", fmt::format("GroundMotion '{}'.{}(t)", name_, what), fmt::format("{}", t),
                     "a finite time [s]");
}

double GroundMotion::acceleration(double t) const {
  CheckTime("acceleration", t);
  return doAcceleration(t);
}

std::optional<double> GroundMotion::displacement(double t) const {
  CheckTime("displacement", t);
  return doDisplacement(t);
}

std::optional<double> GroundMotion::velocity(double t) const {
  CheckTime("velocity", t);
  return doVelocity(t);
}

Vec3 groundDirection(const std::string& name, const std::string& source, const std::string& field) {
  if (name == "x") return Vec3::UnitX();
  if (name == "y") return Vec3::UnitY();
  if (name == "xy" || name == "both") return Vec3(1.0, 1.0, 0.0);
  throw InputError(source, field, name, "\"x\", \"y\" or \"xy\" (\"both\")");
}

GroundExcitation makeExcitation(std::shared_ptr<const GroundMotion> motion, const Vec3& direction) {
  if (!motion) throw InputError("<api>", "GroundExcitation.motion", "null", "a ground motion");
  if (!direction.allFinite() || direction.norm() == 0.0)
    throw InputError("<api>", "GroundExcitation.direction",
                     fmt::format("({}, {}, {})", direction.x(), direction.y(), direction.z()),
                     "a finite non-zero vector");
  return {std::move(motion), direction};
}

}  // namespace abut::ground
