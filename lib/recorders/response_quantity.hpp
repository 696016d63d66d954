#pragma once
// ResponseQuantity: a named scalar response computed from a step sample, e.g. a
// base shear Hx = R_s.row(0) u, a roof displacement, an interface force.
// Linear quantities of u (displacements, drifts, base forces: rows of T or of
// the base reaction matrix) are the common case; interface quantities read the
// contact forces and kinematics.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lib/analysis/recorder.hpp"
#include "lib/core/types.hpp"

namespace abut::inline recorders {

struct ResponseQuantity {
  std::string name;  // column name, e.g. "HxA"
  std::string unit;  // e.g. "kN"
  std::function<double(const StepSample&)> value;
  // Set by linear(name, unit, SparseVector): q = row . u. The EnvelopeRecorder
  // evaluates all such quantities in one pass over a sparse matrix instead of a
  // call each (the same sums in the same order as `value`).
  std::optional<SparseVector> displacement_row = std::nullopt;

  // q = row . u (displacements, drifts as differences of rows, base forces R_s u).
  static ResponseQuantity linear(std::string name, std::string unit, Vector row);
  // The same with a sparse row: O(its nonzeros) per sample (e.g. a base force of
  // one building of a long row touches that building's DOFs only).
  static ResponseQuantity linear(std::string name, std::string unit, SparseVector row);
  // q = row . u' and q = row . u'' (node velocities and accelerations relative to the ground).
  static ResponseQuantity linearVelocity(std::string name, std::string unit, Vector row);
  static ResponseQuantity linearAcceleration(std::string name, std::string unit, Vector row);
  // q = r(column) (an interface force) or z(column) - offset (e.g. a penetration).
  static ResponseQuantity interfaceForce(std::string name, int column, double sign = 1.0);
  static ResponseQuantity interfaceKinematics(std::string name, int column, double offset);
  // q = the k-th ground acceleration [m/s^2].
  static ResponseQuantity groundAcceleration(std::string name, int component);
  static ResponseQuantity time();
};

}  // namespace abut::recorders
