#include "elements/zero_length_spring.hpp"

#include <fmt/format.h>

#include <cmath>

#include "lib/core/errors.hpp"

namespace abut::elements {

std::unique_ptr<Element> ZeroLengthSpring::FromParameters(Parameters& p, ElementContext& context) {
  const auto [i, j] = twoNodes(p, context);
  p.Check(i.ndof == j.ndof, "nodes", "two nodes with the same number of DOFs");
  const std::vector<double> k = p.numbers("k", i.ndof);
  for (double x : k) p.Check(x >= 0.0, "k", "stiffnesses >= 0 ([kN/m] on translations, [kNm/rad] on rotations)");
  return std::make_unique<ZeroLengthSpring>(i.id, j.id, Eigen::Map<const Vector>(k.data(), i.ndof));
}

ZeroLengthSpring::ZeroLengthSpring(NodeId i, NodeId j, const Vector& k)
    : Element({i, j}, static_cast<int>(k.size()), "ZeroLengthSpring"), k_(k) {
  if (i == j) throw InputError("<api>", "ZeroLengthSpring.nodes", fmt::format("{}, {}", i.value, j.value), "two distinct nodes");
  for (int d = 0; d < k_.size(); ++d)
    if (!(std::isfinite(k_(d)) && k_(d) >= 0.0))
      throw InputError("<api>", fmt::format("ZeroLengthSpring.k[{}]", d), fmt::format("{}", k_(d)),
                       "a finite stiffness >= 0");
}

Matrix ZeroLengthSpring::doStiffness(const ElementGeometry&) const {
  const int n = static_cast<int>(k_.size());
  Matrix K = Matrix::Zero(2 * n, 2 * n);
  K.topLeftCorner(n, n) = k_.asDiagonal();
  K.bottomRightCorner(n, n) = k_.asDiagonal();
  K.topRightCorner(n, n) = -k_.asDiagonal().toDenseMatrix();
  K.bottomLeftCorner(n, n) = -k_.asDiagonal().toDenseMatrix();
  return K;
}

}  // namespace abut::elements
