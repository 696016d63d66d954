#pragma once
// DofMap: numbering of a Domain's DOFs and the constraint transformation.
//
// Full DOFs: every DOF of every node, node by node in NodeId order, local order
// of the node (lib/model/node.hpp): full index = offset(node) + local index.
// Each full DOF is
//   fixed   (u = 0; boundary condition),
//   slaved  (ux, uy, rz of a rigid-slab slave node: given by (1) of
//            elements/rigid_slab.hpp from the slab's master node), or
//   free.
// Free DOFs are numbered structure by structure (StructureId order), inside a
// structure node by node, so every structure owns one contiguous range.
// The constraint transformation (transformation method)
//
//     u_full = T_c u_free       (T_c sparse, n_full x n_free)
//
// has a unit entry for each free DOF, the rigid-slab rows of S for slaved DOFs
// and empty rows for fixed DOFs. Assembled matrices are reduced as
// K_free = T_c^T K_full T_c.
#include <vector>

#include "lib/model/domain.hpp"

namespace abut::inline model {

enum class DofStatus { kFree, kFixed, kSlaved };

// A DOF by name: node, which DOF, and the node's structure.
struct DofLabel {
  NodeId node;
  Dof dof = Dof::kUx;
  StructureId structure;
};

// A contiguous range of DOF indices [offset, offset + count).
struct DofRange {
  int offset = 0;
  int count = 0;
};

class DofMap final {
 public:
  explicit DofMap(const Domain& domain);

  int numFull() const { return num_full_; }
  int numFree() const { return static_cast<int>(free_labels_.size()); }
  int nodeOffset(NodeId node) const { return offsets_[static_cast<std::size_t>(node.value)]; }
  int fullIndex(NodeId node, Dof dof) const;
  DofStatus status(int full_index) const { return status_[static_cast<std::size_t>(full_index)]; }
  // -1 unless the full DOF is free.
  int freeIndex(int full_index) const { return free_index_[static_cast<std::size_t>(full_index)]; }
  const std::vector<DofLabel>& freeLabels() const { return free_labels_; }
  DofRange freeRange(StructureId s) const { return ranges_[static_cast<std::size_t>(s.value)]; }
  const SparseMatrix& constraint() const { return T_; }

 private:
  int num_full_ = 0;
  std::vector<int> offsets_;
  std::vector<int> ndof_;
  std::vector<DofStatus> status_;
  std::vector<int> free_index_;
  std::vector<DofLabel> free_labels_;
  std::vector<DofRange> ranges_;
  SparseMatrix T_;
};

}  // namespace abut::model
