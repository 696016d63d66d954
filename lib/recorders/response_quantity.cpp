#include "lib/recorders/response_quantity.hpp"

namespace abut::inline recorders {

ResponseQuantity ResponseQuantity::linear(std::string name, std::string unit, Vector row) {
  return {std::move(name), std::move(unit), [row = std::move(row)](const StepSample& s) { return row.dot(*s.u); }};
}

ResponseQuantity ResponseQuantity::linear(std::string name, std::string unit, SparseVector row) {
  ResponseQuantity q{std::move(name), std::move(unit), [row](const StepSample& s) {
                       const Vector& u = *s.u;
                       double q = 0.0;
                       for (SparseVector::InnerIterator it(row); it; ++it) q += it.value() * u[it.index()];
                       return q;
                     }};
  q.displacement_row = std::move(row);
  return q;
}

ResponseQuantity ResponseQuantity::linearVelocity(std::string name, std::string unit, Vector row) {
  return {std::move(name), std::move(unit), [row = std::move(row)](const StepSample& s) { return row.dot(*s.v); }};
}

ResponseQuantity ResponseQuantity::linearAcceleration(std::string name, std::string unit, Vector row) {
  return {std::move(name), std::move(unit), [row = std::move(row)](const StepSample& s) { return row.dot(*s.a); }};
}

ResponseQuantity ResponseQuantity::interfaceForce(std::string name, int column, double sign) {
  return {std::move(name), "kN", [column, sign](const StepSample& s) {
            return s.r && s.r->size() > column ? sign * (*s.r)(column) : 0.0;
          }};
}

ResponseQuantity ResponseQuantity::interfaceKinematics(std::string name, int column, double offset) {
  return {std::move(name), "m", [column, offset](const StepSample& s) {
            return s.z && s.z->size() > column ? (*s.z)(column) - offset : -offset;
          }};
}

ResponseQuantity ResponseQuantity::groundAcceleration(std::string name, int component) {
  return {std::move(name), "m/s^2", [component](const StepSample& s) {
            return s.ground_acceleration && s.ground_acceleration->size() > component
                       ? (*s.ground_acceleration)(component)
                       : 0.0;
          }};
}

ResponseQuantity ResponseQuantity::time() {
  return {"t", "s", [](const StepSample& s) { return s.t; }};
}

}  // namespace abut::recorders
