#include "contact/component_partition.hpp"

#include <algorithm>
#include <numeric>

namespace abut::contact {

void ComponentPartition::Reset(int nodes, int pairs) {
  parent_.resize(static_cast<size_t>(nodes));
  std::iota(parent_.begin(), parent_.end(), 0);
  if (static_cast<int>(groups_.size()) < pairs) groups_.resize(static_cast<size_t>(pairs));
}

int ComponentPartition::Find(int a) {
  auto& parent = parent_;
  while (parent[static_cast<size_t>(a)] != a)
    a = parent[static_cast<size_t>(a)] = parent[static_cast<size_t>(parent[static_cast<size_t>(a)])];
  return a;
}

void ComponentPartition::Join(int a, int b) {
  const int ra = Find(a), rb = Find(b);
  if (ra != rb) parent_[static_cast<size_t>(std::max(ra, rb))] = std::min(ra, rb);
}

void ComponentPartition::ByStructures(const std::vector<char>& candidate, const std::vector<int>& offsets,
                                      const std::vector<int>& structures, int num_structures) {
  const int np = static_cast<int>(candidate.size());
  Reset(np + num_structures, np);
  // Structure s is node np + s: a root is always the smallest pair id of its component.
  for (int j = 0; j < np; ++j) {
    if (!candidate[static_cast<size_t>(j)]) continue;
    for (int e = offsets[static_cast<size_t>(j)]; e < offsets[static_cast<size_t>(j) + 1]; ++e)
      Join(j, np + structures[static_cast<size_t>(e)]);
  }
  Group(candidate);
}

void ComponentPartition::ByCoupling(const std::vector<char>& candidate, const SparseMatrix& W,
                                    const std::vector<int>& first_column, const std::vector<int>& num_tangents,
                                    const std::vector<int>& column_pair) {
  const int np = static_cast<int>(candidate.size());
  Reset(np, np);
  for (int j = 0; j < np; ++j) {
    if (!candidate[static_cast<size_t>(j)]) continue;
    const int c0 = first_column[static_cast<size_t>(j)];
    for (int c = c0; c <= c0 + num_tangents[static_cast<size_t>(j)]; ++c)
      for (SparseMatrix::InnerIterator it(W, c); it; ++it) {
        const int k = column_pair[static_cast<size_t>(it.row())];
        if (k == j || !candidate[static_cast<size_t>(k)] || it.value() == 0.0) continue;
        Join(j, k);
      }
  }
  Group(candidate);
}

void ComponentPartition::Group(const std::vector<char>& candidate) {
  for (int root : roots_) groups_[static_cast<size_t>(root)].clear();
  roots_.clear();
  for (int j = 0; j < static_cast<int>(candidate.size()); ++j) {
    if (!candidate[static_cast<size_t>(j)]) continue;
    const int root = Find(j);
    if (root == j) roots_.push_back(j);
    groups_[static_cast<size_t>(root)].push_back(j);
  }
}

}  // namespace abut::contact
