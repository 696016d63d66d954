#include "elements/lumped_mass.hpp"

#include <fmt/format.h>

#include <cmath>

#include "lib/core/errors.hpp"

namespace abut::elements {

std::unique_ptr<Element> LumpedMass::FromParameters(Parameters& p, ElementContext& context) {
  const ElementNode n = context.node(p.string("node"), p.field("node"));
  const std::vector<double> m = p.numbers("m", n.ndof);
  for (double x : m) p.Check(x >= 0.0, "m", "masses >= 0 ([t] on translations, [t m^2] on rotations)");
  return std::make_unique<LumpedMass>(n.id, Eigen::Map<const Vector>(m.data(), n.ndof));
}

LumpedMass::LumpedMass(NodeId node, const Vector& masses)
    : Element({node}, static_cast<int>(masses.size()), "LumpedMass"), m_(masses) {
  for (int d = 0; d < m_.size(); ++d)
    if (!(std::isfinite(m_(d)) && m_(d) >= 0.0))
      throw InputError("<api>", fmt::format("LumpedMass.masses[{}]", d), fmt::format("{}", m_(d)),
                       "a finite mass >= 0");
}

Matrix LumpedMass::doStiffness(const ElementGeometry&) const { return Matrix::Zero(numDofs(), numDofs()); }

Matrix LumpedMass::doMass(const ElementGeometry&) const { return m_.asDiagonal(); }

}  // namespace abut::elements
