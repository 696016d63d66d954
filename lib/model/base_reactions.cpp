#include "lib/model/base_reactions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "lib/core/errors.hpp"

namespace abut::inline model {

SparseRowMatrix elementEndForceRows(const Domain& domain, const ReducedModel& model, ElementId element) {
  const elements::Element& el = domain.element(element);
  const elements::ElementGeometry g = domain.geometry(element);
  const int nd = el.dofsPerNode();
  // T_e on the reduced DOFs it touches only (columns `cols`), dense: numDofs x k.
  std::vector<SparseRowMatrix> node_rows;
  std::vector<int> cols;
  for (const NodeId& n : el.nodes()) {
    node_rows.push_back(model.nodeRowsSparse(n));
    const SparseRowMatrix& r = node_rows.back();
    for (int i = 0; i < r.outerSize(); ++i)
      for (SparseRowMatrix::InnerIterator it(r, i); it; ++it) cols.push_back(static_cast<int>(it.col()));
  }
  std::sort(cols.begin(), cols.end());
  cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
  const auto local = [&](Eigen::Index c) {
    return static_cast<int>(std::lower_bound(cols.begin(), cols.end(), static_cast<int>(c)) - cols.begin());
  };
  Matrix Te = Matrix::Zero(el.numDofs(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t k = 0; k < node_rows.size(); ++k)
    for (int i = 0; i < nd; ++i)
      for (SparseRowMatrix::InnerIterator it(node_rows[k], i); it; ++it)
        Te(static_cast<Eigen::Index>(k) * nd + i, local(it.col())) = it.value();
  Matrix ke = el.stiffness(g);
  const double N = domain.axialForce(element);
  if (model.includes_geometric && N != 0.0) ke += el.geometricStiffness(g, N);
  const Matrix E = ke * Te;
  std::vector<Triplet> t;
  for (Eigen::Index c = 0; c < E.cols(); ++c)
    for (Eigen::Index r = 0; r < E.rows(); ++r)
      if (E(r, c) != 0.0) t.emplace_back(static_cast<int>(r), cols[static_cast<std::size_t>(c)], E(r, c));
  SparseRowMatrix out(el.numDofs(), model.size());
  out.setFromTriplets(t.begin(), t.end());
  return out;
}

SparseRowMatrix nodeReactionRows(const Domain& domain, const ReducedModel& model, NodeId node) {
  const Node& n = domain.node(node);
  SparseRowMatrix r(n.ndof, model.size());
  if (!n.hasFixedDof()) return r;
  std::vector<Triplet> t;
  for (const ElementId& e : domain.elementsAt(node)) {
    const elements::Element& el = domain.element(e);
    const SparseRowMatrix E = elementEndForceRows(domain, model, e);
    for (std::size_t k = 0; k < el.nodes().size(); ++k) {
      if (el.nodes()[k] != node) continue;
      for (int d = 0; d < n.ndof; ++d) {
        if (!n.isFixed(d)) continue;  // the other components vanish at equilibrium
        for (SparseRowMatrix::InnerIterator it(E, static_cast<Eigen::Index>(k) * n.ndof + d); it; ++it)
          t.emplace_back(d, static_cast<int>(it.col()), it.value());
      }
    }
  }
  r.setFromTriplets(t.begin(), t.end());
  return r;
}

namespace {

// Adds the base-force rows of support node n to the triplets of its structure.
void AddSupport(const Domain& domain, const ReducedModel& model, const Node& n, std::vector<Triplet>& t) {
  const Vec3 c = model.structure(n.structure).centre;
  const auto add = [&t](int row, const SparseRowMatrix& r, int from, double factor) {
    if (from < 0) return;
    for (SparseRowMatrix::InnerIterator it(r, from); it; ++it)
      t.emplace_back(row, static_cast<int>(it.col()), factor * it.value());
  };
  const SparseRowMatrix r = nodeReactionRows(domain, model, n.id);
  const int ix = dofIndex(n.ndof, Dof::kUx), iy = dofIndex(n.ndof, Dof::kUy), iz = dofIndex(n.ndof, Dof::kRz);
  const double dx = n.coordinates.x() - c.x(), dy = n.coordinates.y() - c.y();
  add(0, r, ix, -1.0);  // Hx = -sum r_x
  add(1, r, iy, -1.0);  // Hy = -sum r_y
  add(2, r, iy, -dx);   // Mz = -sum (dx r_y - dy r_x + m_z)
  add(2, r, ix, dy);
  add(2, r, iz, -1.0);
}

SparseRowMatrix fromTriplets(const std::vector<Triplet>& t, int n) {
  SparseRowMatrix R(3, n);
  R.setFromTriplets(t.begin(), t.end());
  R.prune(0.0, 0.0);
  return R;
}

}  // namespace

SparseRowMatrix baseReactionRows(const Domain& domain, const ReducedModel& model, StructureId structure) {
  (void)model.structure(structure);
  std::vector<Triplet> t;
  for (int i = 0; i < domain.numNodes(); ++i) {
    const Node& n = domain.node(NodeId(i));
    if (n.structure == structure && n.hasFixedDof()) AddSupport(domain, model, n, t);
  }
  return fromTriplets(t, model.size());
}

std::vector<SparseRowMatrix> baseReactionRows(const Domain& domain, const ReducedModel& model) {
  std::vector<std::vector<Triplet>> t(model.structures.size());
  for (int i = 0; i < domain.numNodes(); ++i) {
    const Node& n = domain.node(NodeId(i));
    if (n.hasFixedDof()) AddSupport(domain, model, n, t.at(static_cast<std::size_t>(n.structure.value)));
  }
  std::vector<SparseRowMatrix> rows;
  for (const auto& ts : t) rows.push_back(fromTriplets(ts, model.size()));
  return rows;
}

Matrix elementEndForceMatrix(const Domain& domain, const ReducedModel& model, ElementId element) {
  return Matrix(elementEndForceRows(domain, model, element));
}

Matrix nodeReactionMatrix(const Domain& domain, const ReducedModel& model, NodeId node) {
  return Matrix(nodeReactionRows(domain, model, node));
}

Matrix baseReactionMatrix(const Domain& domain, const ReducedModel& model, StructureId structure) {
  return Matrix(baseReactionRows(domain, model, structure));
}

}  // namespace abut::model
