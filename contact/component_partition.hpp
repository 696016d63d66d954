#pragma once
// ComponentPartition: the candidate pairs of a large interface split into
// independent LCPs. Two pairs are coupled iff they touch a common structure:
// W_ij = b_i^T K_hat^-1 b_j = 0 otherwise, K_hat being block diagonal by
// structure. The LCP of the candidates is then block diagonal, one block per
// connected component of the coupling graph, and each block can be solved on
// its own (lib/contact_coupling.hpp).
//
// Two ways to find the graph's edges:
//  * ByStructures(): through the structures each pair touches (union-find over
//    pairs and structures; O(candidates x structures per pair));
//  * ByCoupling(): through the nonzeros of W's columns (reads W).
// Both give the same components. A component is named by its root, its
// smallest pair id; roots() comes out ascending and members(root) ascending,
// so the partition (and everything solved from it) is deterministic.
#include <vector>

#include "lib/core/types.hpp"

namespace abut::contact {

class ComponentPartition {
 public:
  // candidate[j] != 0: pair j takes part. Pair j touches the structures
  // structures[offsets[j] .. offsets[j+1]) (ids < num_structures).
  void ByStructures(const std::vector<char>& candidate, const std::vector<int>& offsets,
                    const std::vector<int>& structures, int num_structures);
  // Pair j has the columns first_column[j] .. first_column[j] + num_tangents[j] of
  // W; column_pair maps a column to its pair. A nonzero W entry couples two pairs.
  void ByCoupling(const std::vector<char>& candidate, const SparseMatrix& W, const std::vector<int>& first_column,
                  const std::vector<int>& num_tangents, const std::vector<int>& column_pair);

  [[nodiscard]] const std::vector<int>& roots() const { return roots_; }
  [[nodiscard]] const std::vector<int>& members(int root) const { return groups_[static_cast<size_t>(root)]; }

 private:
  void Reset(int nodes, int pairs);
  int Find(int a);
  void Join(int a, int b);  // the larger root points to the smaller
  void Group(const std::vector<char>& candidate);

  std::vector<int> parent_;
  std::vector<std::vector<int>> groups_;  // members, by root (cleared lazily)
  std::vector<int> roots_;
};

}  // namespace abut::contact
