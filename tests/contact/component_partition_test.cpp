// ComponentPartition: known block structures split into their components, by
// structures and by the nonzeros of W; roots are the smallest pair ids, members
// ascending, non-candidates never link, a stored zero of W couples nothing, and
// a reused partition forgets the previous grouping.
#include "contact/component_partition.hpp"

#include <gtest/gtest.h>

namespace abut::contact {
namespace component_partition_test {

using Ints = std::vector<int>;

// Pairs 0..4 over structures 0..3: pair 0 joins 0-1, 1 joins 2-3, 2 joins 1-2,
// 3 touches 1, 4 touches 3 (CSR: pair j touches structures[offsets[j] .. offsets[j+1])).
const Ints kOffsets = {0, 2, 4, 6, 7, 8};
const Ints kStructures = {0, 1, 2, 3, 1, 2, 1, 3};

TEST(ComponentPartition, ByStructuresSplitsAtTheNonCandidateBridge) {
  // Without pair 2 nothing links structures 1 and 2: {0, 3} and {1, 4}.
  ComponentPartition part;
  part.ByStructures({1, 1, 0, 1, 1}, kOffsets, kStructures, 4);
  EXPECT_EQ(part.roots(), (Ints{0, 1}));
  EXPECT_EQ(part.members(0), (Ints{0, 3}));
  EXPECT_EQ(part.members(1), (Ints{1, 4}));
}

TEST(ComponentPartition, ByStructuresBridgeJoinsAllAndReuseForgetsOldGroups) {
  ComponentPartition part;
  part.ByStructures({1, 1, 0, 1, 1}, kOffsets, kStructures, 4);
  part.ByStructures({1, 1, 1, 1, 1}, kOffsets, kStructures, 4);
  EXPECT_EQ(part.roots(), (Ints{0}));
  EXPECT_EQ(part.members(0), (Ints{0, 1, 2, 3, 4}));
  // Only pair 4 left: its own component (the old group of root 1 is not reported).
  part.ByStructures({0, 0, 0, 0, 1}, kOffsets, kStructures, 4);
  EXPECT_EQ(part.roots(), (Ints{4}));
  EXPECT_EQ(part.members(4), (Ints{4}));
}

TEST(ComponentPartition, RootIsTheSmallestPairWhateverTheJoinOrder) {
  // Pair 2 links pair 1 (structure 0) and pair 0 (structure 2) only after both
  // were seen; a pair touching no shared structure (3 on 1) stays alone.
  ComponentPartition part;
  part.ByStructures({1, 1, 1, 1}, {0, 1, 2, 4, 5}, {2, 0, 0, 2, 1}, 3);
  EXPECT_EQ(part.roots(), (Ints{0, 3}));
  EXPECT_EQ(part.members(0), (Ints{0, 1, 2}));
  EXPECT_EQ(part.members(3), (Ints{3}));
}

TEST(ComponentPartition, ByCouplingFollowsTheNonzerosOfW) {
  // Pairs 0 (column 0), 1 (columns 1-2, one tangent), 2 (column 3), 3 (column 4).
  // W couples pair 1's tangent with pair 2; a stored exact zero couples 0 and 3.
  const Ints first_column = {0, 1, 3, 4}, num_tangents = {0, 1, 0, 0}, column_pair = {0, 1, 1, 2, 3};
  std::vector<Triplet> t;
  for (int i = 0; i < 5; ++i) t.emplace_back(i, i, 1.0);
  t.emplace_back(2, 3, 0.5);
  t.emplace_back(3, 2, 0.5);
  t.emplace_back(0, 4, 0.0);
  t.emplace_back(4, 0, 0.0);
  SparseMatrix W(5, 5);
  W.setFromTriplets(t.begin(), t.end());
  ASSERT_EQ(W.nonZeros(), 9);  // the zeros are stored
  ComponentPartition part;
  part.ByCoupling({1, 1, 1, 1}, W, first_column, num_tangents, column_pair);
  EXPECT_EQ(part.roots(), (Ints{0, 1, 3}));
  EXPECT_EQ(part.members(1), (Ints{1, 2}));
  EXPECT_EQ(part.members(0), (Ints{0}));
  // Pair 1 not a candidate: pair 2 is cut off from it.
  part.ByCoupling({1, 0, 1, 1}, W, first_column, num_tangents, column_pair);
  EXPECT_EQ(part.roots(), (Ints{0, 2, 3}));
  EXPECT_EQ(part.members(2), (Ints{2}));
}

TEST(ComponentPartition, BothWaysAgreeOnAChainOfBuildings) {
  // Four buildings in a row, pair j between buildings j and j + 1, frictionless:
  // W couples neighbouring pairs (they share a building) and nothing else.
  const Ints offsets = {0, 2, 4, 6}, structures = {0, 1, 1, 2, 2, 3};
  std::vector<Triplet> t;
  for (int i = 0; i < 3; ++i) t.emplace_back(i, i, 2.0);
  for (int i = 0; i + 1 < 3; ++i) {
    t.emplace_back(i, i + 1, -1.0);
    t.emplace_back(i + 1, i, -1.0);
  }
  SparseMatrix W(3, 3);
  W.setFromTriplets(t.begin(), t.end());
  for (const std::vector<char>& candidate :
       {std::vector<char>{1, 1, 1}, std::vector<char>{1, 0, 1}, std::vector<char>{0, 1, 1}}) {
    ComponentPartition a, b;
    a.ByStructures(candidate, offsets, structures, 4);
    b.ByCoupling(candidate, W, {0, 1, 2}, {0, 0, 0}, {0, 1, 2});
    ASSERT_EQ(a.roots(), b.roots());
    for (int root : a.roots()) EXPECT_EQ(a.members(root), b.members(root));
  }
  ComponentPartition a;
  a.ByStructures({1, 0, 1}, offsets, structures, 4);
  EXPECT_EQ(a.roots(), (Ints{0, 2}));
}

}  // namespace component_partition_test
}  // namespace abut::contact
