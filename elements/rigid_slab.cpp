#include "elements/rigid_slab.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "lib/core/errors.hpp"

namespace abut::elements {

RigidSlab::RigidSlab(NodeId master, const Vec3& master_point, std::vector<NodeId> slaves, double mass,
                     double polar_inertia)
    : master_(master), master_point_(master_point), slaves_(std::move(slaves)), mass_(mass), polar_inertia_(polar_inertia) {
  if (!master_point_.allFinite()) throw InputError("<api>", "RigidSlab.master_point", "non-finite", "finite coordinates");
  if (!(std::isfinite(mass_) && mass_ >= 0.0))
    throw InputError("<api>", "RigidSlab.mass", fmt::format("{}", mass_), "a finite mass >= 0 [t]");
  if (!(std::isfinite(polar_inertia_) && polar_inertia_ >= 0.0))
    throw InputError("<api>", "RigidSlab.polar_inertia", fmt::format("{}", polar_inertia_),
                     "a finite polar moment of inertia >= 0 [t m^2]");
  if (slaves_.empty()) throw InputError("<api>", "RigidSlab.slaves", "[]", "at least one slave node");
  std::vector<NodeId> sorted = slaves_;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw InputError("<api>", "RigidSlab.slaves", "a repeated node", "distinct slave nodes");
  if (std::find(sorted.begin(), sorted.end(), master_) != sorted.end())
    throw InputError("<api>", "RigidSlab.slaves", fmt::format("node {}", master_.value), "slaves other than the master node");
}

Mat3 RigidSlab::constraintMatrix(const Vec3& p) const {
  Mat3 S = Mat3::Identity();
  S(0, 2) = -(p.y() - master_point_.y());
  S(1, 2) = p.x() - master_point_.x();
  return S;
}

std::array<int, 3> RigidSlab::slavedDofs(int ndof) {
  if (ndof == 3) return {0, 1, 2};
  if (ndof == 6) return {0, 1, 5};
  throw InputError("<api>", "RigidSlab.ndof", std::to_string(ndof), "3 or 6");
}

}  // namespace abut::elements
