#include "lib/model/dof_map.hpp"

#include <fmt/format.h>

#include "lib/core/errors.hpp"

namespace abut::inline model {

DofMap::DofMap(const Domain& domain) {
  const int nn = domain.numNodes();
  offsets_.resize(static_cast<std::size_t>(nn));
  ndof_.resize(static_cast<std::size_t>(nn));
  for (int i = 0; i < nn; ++i) {
    const Node& n = domain.node(NodeId(i));
    offsets_[static_cast<std::size_t>(i)] = num_full_;
    ndof_[static_cast<std::size_t>(i)] = n.ndof;
    num_full_ += n.ndof;
  }
  status_.assign(static_cast<std::size_t>(num_full_), DofStatus::kFree);
  free_index_.assign(static_cast<std::size_t>(num_full_), -1);

  for (int i = 0; i < nn; ++i) {
    const Node& n = domain.node(NodeId(i));
    const int o = offsets_[static_cast<std::size_t>(i)];
    for (int d = 0; d < n.ndof; ++d)
      if (n.isFixed(d)) status_[static_cast<std::size_t>(o + d)] = DofStatus::kFixed;
    if (domain.slabOf(n.id))
      for (int d : elements::RigidSlab::slavedDofs(n.ndof)) {
        ABUT_ASSERT(status_[static_cast<std::size_t>(o + d)] == DofStatus::kFree, "node {} dof {} fixed and slaved",
                    i, d);
        status_[static_cast<std::size_t>(o + d)] = DofStatus::kSlaved;
      }
  }

  // Free numbering grouped by structure.
  std::vector<std::vector<int>> by_structure(static_cast<std::size_t>(domain.numStructures()));
  for (int i = 0; i < nn; ++i) by_structure[static_cast<std::size_t>(domain.node(NodeId(i)).structure.value)].push_back(i);
  ranges_.resize(by_structure.size());
  for (std::size_t s = 0; s < by_structure.size(); ++s) {
    ranges_[s].offset = numFree();
    for (int i : by_structure[s]) {
      const Node& n = domain.node(NodeId(i));
      const int o = offsets_[static_cast<std::size_t>(i)];
      for (int d = 0; d < n.ndof; ++d)
        if (status_[static_cast<std::size_t>(o + d)] == DofStatus::kFree) {
          free_index_[static_cast<std::size_t>(o + d)] = numFree();
          free_labels_.push_back(DofLabel{n.id, dofAt(n.ndof, d), n.structure});
        }
    }
    ranges_[s].count = numFree() - ranges_[s].offset;
  }

  std::vector<Triplet> t;
  for (int f = 0; f < num_full_; ++f)
    if (status_[static_cast<std::size_t>(f)] == DofStatus::kFree) t.emplace_back(f, free_index_[static_cast<std::size_t>(f)], 1.0);
  for (int s = 0; s < domain.numSlabs(); ++s) {
    const elements::RigidSlab& slab = domain.slab(SlabId(s));
    const Node& master = domain.node(slab.masterNode());
    const auto mdofs = elements::RigidSlab::slavedDofs(master.ndof);
    int mfree[3];
    for (int k = 0; k < 3; ++k) {
      mfree[k] = free_index_[static_cast<std::size_t>(nodeOffset(master.id) + mdofs[static_cast<std::size_t>(k)])];
      ABUT_ASSERT(mfree[k] >= 0, "slab {} master DOF {} not free", s, k);
    }
    for (const NodeId& sid : slab.slaves()) {
      const Node& n = domain.node(sid);
      const Mat3 S = slab.constraintMatrix(n.coordinates);
      const auto sdofs = elements::RigidSlab::slavedDofs(n.ndof);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          if (S(r, c) != 0.0) t.emplace_back(nodeOffset(sid) + sdofs[static_cast<std::size_t>(r)], mfree[c], S(r, c));
    }
  }
  T_.resize(num_full_, numFree());
  T_.setFromTriplets(t.begin(), t.end());
}

int DofMap::fullIndex(NodeId node, Dof dof) const {
  if (node.value < 0 || node.value >= static_cast<int>(offsets_.size()))
    throw InputError("<api>", "DofMap.fullIndex.node", std::to_string(node.value), "a node of the model");
  const int i = dofIndex(ndof_[static_cast<std::size_t>(node.value)], dof);
  if (i < 0)
    throw InputError("<api>", "DofMap.fullIndex.dof", std::string(dofName(dof)),
                     fmt::format("a DOF of node {} (ndof {})", node.value, ndof_[static_cast<std::size_t>(node.value)]));
  return nodeOffset(node) + i;
}

}  // namespace abut::model
