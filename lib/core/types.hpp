#pragma once
// Basic vocabulary of abut: linear-algebra aliases and strong ids.
// Units throughout: kN, m, s, tonne (t = kN s^2/m), rad.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <compare>
#include <cstddef>
#include <functional>

namespace abut {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using SparseMatrix = Eigen::SparseMatrix<double>;
using SparseRowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;  // cheap row extraction
using SparseVector = Eigen::SparseVector<double>;
using Triplet = Eigen::Triplet<double>;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// A typed index: NodeId and PairId cannot be mixed up. `value` is the position
// in the owning container (dense, from 0).
template <class Tag>
struct StrongId {
  int value = -1;
  constexpr StrongId() = default;
  constexpr explicit StrongId(int v) : value(v) {}
  [[nodiscard]] constexpr bool valid() const { return value >= 0; }
  constexpr auto operator<=>(const StrongId&) const = default;
};

using NodeId = StrongId<struct NodeTag>;
using ElementId = StrongId<struct ElementTag>;
using SlabId = StrongId<struct SlabTag>;
using StructureId = StrongId<struct StructureTag>;
using InterfaceId = StrongId<struct InterfaceTag>;
using PairId = StrongId<struct PairTag>;

}  // namespace abut

template <class Tag>
struct std::hash<abut::StrongId<Tag>> {
  std::size_t operator()(const abut::StrongId<Tag>& id) const noexcept { return std::hash<int>{}(id.value); }
};
