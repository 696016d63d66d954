#include "lib/model/reduced_model.hpp"

#include <fmt/format.h>

#include <vector>

#include "lib/core/errors.hpp"

namespace abut::inline model {

const ReducedStructure& ReducedModel::structure(StructureId s) const {
  if (s.value < 0 || s.value >= static_cast<int>(structures.size()))
    throw InputError("<api>", "ReducedModel.structure", std::to_string(s.value),
                     fmt::format("a StructureId in [0, {})", structures.size()));
  return structures[static_cast<std::size_t>(s.value)];
}

Matrix ReducedModel::block(const SparseMatrix& a, StructureId s) const {
  const DofRange r = range(s);
  if (a.rows() != size() || a.cols() != size())
    throw InputError("<api>", "ReducedModel.block.a", fmt::format("{}x{}", a.rows(), a.cols()),
                     fmt::format("{}x{}", size(), size()));
  return Matrix(a.block(r.offset, r.offset, r.count, r.count));
}

void ReducedModel::CheckNode(NodeId node) const {
  if (node.value < 0 || node.value >= static_cast<int>(node_offsets.size()))
    throw InputError("<api>", "ReducedModel.node", std::to_string(node.value),
                     fmt::format("a NodeId in [0, {})", node_offsets.size()));
}

int ReducedModel::index(NodeId node, Dof dof) const {
  CheckNode(node);
  for (int i = 0; i < size(); ++i)
    if (labels[static_cast<std::size_t>(i)].node == node && labels[static_cast<std::size_t>(i)].dof == dof) return i;
  return -1;
}

SparseRowMatrix ReducedModel::nodeRowsSparse(NodeId node) const {
  CheckNode(node);
  const int o = node_offsets[static_cast<std::size_t>(node.value)];
  const int nd = node_ndof[static_cast<std::size_t>(node.value)];
  if (T_rows.rows() == T.rows() && T_rows.cols() == T.cols() && T_rows.nonZeros() == T.nonZeros())
    return T_rows.middleRows(o, nd);
  // No row-major copy (a model not made by assemble): scan the column-major T.
  std::vector<Triplet> t;
  for (int c = 0; c < T.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(T, c); it; ++it)
      if (it.row() >= o && it.row() < o + nd) t.emplace_back(it.row() - o, c, it.value());
  SparseRowMatrix rows(nd, size());
  rows.setFromTriplets(t.begin(), t.end());
  return rows;
}

SparseRowMatrix ReducedModel::slabPointRowsSparse(SlabId slab, const Vec3& p) const {
  if (slab.value < 0 || slab.value >= static_cast<int>(slab_masters.size()))
    throw InputError("<api>", "ReducedModel.slabPointRows.slab", std::to_string(slab.value),
                     fmt::format("a SlabId in [0, {})", slab_masters.size()));
  const NodeId m = slab_masters[static_cast<std::size_t>(slab.value)];
  const SparseRowMatrix mr = nodeRowsSparse(m);
  const int nd = node_ndof[static_cast<std::size_t>(m.value)];
  const int irz = dofIndex(nd, Dof::kRz);
  const Vec3& c = node_coordinates[static_cast<std::size_t>(m.value)];
  // ux = Ux - (y - yc) Rz, uy = Uy + (x - xc) Rz, rz = Rz.
  std::vector<Triplet> t;
  const auto add = [&](int to, int from, double factor) {
    for (SparseRowMatrix::InnerIterator it(mr, from); it; ++it) t.emplace_back(to, it.col(), factor * it.value());
  };
  add(0, 0, 1.0);
  add(0, irz, -(p.y() - c.y()));
  add(1, 1, 1.0);
  add(1, irz, p.x() - c.x());
  add(2, irz, 1.0);
  SparseRowMatrix rows(3, size());
  rows.setFromTriplets(t.begin(), t.end());
  rows.prune(0.0, 0.0);
  return rows;
}

Vector ReducedModel::nodeDisplacement(NodeId node, const Vector& u) const {
  if (u.size() != size())
    throw InputError("<api>", "ReducedModel.nodeDisplacement.u", fmt::format("size {}", u.size()),
                     fmt::format("size {}", size()));
  return nodeRowsSparse(node) * u;
}

Vector ReducedModel::influenceVector(Dof direction, DofRange rows) const {
  if (direction != Dof::kUx && direction != Dof::kUy && direction != Dof::kUz && direction != Dof::kRz)
    throw InputError("<api>", "ReducedModel.influenceVector.direction", std::string(dofName(direction)),
                     "ux, uy, uz (ground translation) or rz (rotation about the structure's centre)");
  if (rows.offset < 0 || rows.count < 0 || rows.offset + rows.count > size())
    throw InputError("<api>", "ReducedModel.influenceVector.rows", fmt::format("[{}, {})", rows.offset, rows.offset + rows.count),
                     fmt::format("a range inside [0, {})", size()));
  Vector iota = Vector::Zero(rows.count);
  for (int k = 0; k < rows.count; ++k) {
    const DofLabel& l = labels[static_cast<std::size_t>(rows.offset + k)];
    if (direction != Dof::kRz) {
      iota(k) = l.dof == direction ? 1.0 : 0.0;
      continue;
    }
    const Vec3& x = node_coordinates[static_cast<std::size_t>(l.node.value)];
    const Vec3& c = structure(l.structure).centre;
    if (l.dof == Dof::kUx) iota(k) = -(x.y() - c.y());
    if (l.dof == Dof::kUy) iota(k) = x.x() - c.x();
    if (l.dof == Dof::kRz) iota(k) = 1.0;
  }
  return iota;
}

}  // namespace abut::model
