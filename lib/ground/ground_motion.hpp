#pragma once
// Ground motions: the time history a_g(t) [m/s^2] of a rigid ground translation,
// and the direction it acts along.
//
// Equation of motion relative to the ground (DESIGN.md (1)):
//     M u'' + C u' + K u = -M i a_g(t),
// with i the influence vector of the excitation direction. GroundExcitation pairs a
// GroundMotion with a direction vector d in global coordinates, so the ground
// acceleration vector is d a_g(t): d = (1,0,0) for x, (0,1,0) for y, (1,1,0) for the
// same record applied along both x and y. d is not normalised (the record's
// amplitude along each axis is d_k a_g).
//
// Units: s, m/s^2 (records in g are converted when read; see ground_motion_io.hpp).
// Sign: a_g > 0 accelerates the ground towards +d.
// Implementations: AnalyticDecayingSine (ground_motion_analytic_decaying_sine.hpp),
// TabulatedAcceleration (ground_motion_tabulated_acceleration.hpp).
#include <memory>
#include <optional>
#include <string>

#include "lib/core/types.hpp"

namespace abut::inline ground {

class GroundMotion {
 public:
  virtual ~GroundMotion() = default;

  // a_g(t) [m/s^2]; t must be finite. Zero before t = 0 and after duration()
  // unless the motion is analytic for all t >= 0.
  double acceleration(double t) const;
  // u_g(t) [m] and u_g'(t) [m/s] when the motion knows them (analytic motions);
  // std::nullopt otherwise (a tabulated acceleration does not).
  std::optional<double> displacement(double t) const;
  std::optional<double> velocity(double t) const;
  // Length of the record [s] (an analytic motion reports its nominal duration).
  double duration() const { return doDuration(); }
  const std::string& name() const { return name_; }

 protected:
  explicit GroundMotion(std::string name) : name_(std::move(name)) {}

 private:
  virtual double doAcceleration(double t) const = 0;
  virtual std::optional<double> doDisplacement(double) const { return std::nullopt; }
  virtual std::optional<double> doVelocity(double) const { return std::nullopt; }
  virtual double doDuration() const = 0;
  void CheckTime(const char* what, double t) const;

  std::string name_;
};

struct IntensityTarget;  // lib/ground/record_scaling.hpp
struct RecordScaling;

// A motion and the direction it acts along (see the file comment).
struct GroundExcitation {
  std::shared_ptr<const GroundMotion> motion;
  Vec3 direction = Vec3::UnitX();
  std::string file;                              // the record file it was read from ("" otherwise)
  std::shared_ptr<const RecordScaling> scaling;  // how it was scaled to a target intensity (null: not)
  // A target at a structure's period (IntensityTarget::structure): `motion` is the
  // record unscaled until the scene is prepared and the period known (null: none).
  std::shared_ptr<const IntensityTarget> deferred_target;

  // d a_g(t) [m/s^2].
  Vec3 acceleration(double t) const { return direction * motion->acceleration(t); }
};

// "x" -> (1,0,0), "y" -> (0,1,0), "xy" or "both" -> (1,1,0); anything else throws
// InputError naming `source` and `field`.
Vec3 groundDirection(const std::string& name, const std::string& source = "<api>",
                     const std::string& field = "direction");

// Checks the motion is set and the direction finite and non-zero.
GroundExcitation makeExcitation(std::shared_ptr<const GroundMotion> motion, const Vec3& direction);

}  // namespace abut::ground
