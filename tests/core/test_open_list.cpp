#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "search/open_list.hpp"

namespace hyposcope::search {
namespace {

TEST(OpenList, PopsInKeyOrderWithUpdatesAndRemovals) {
  OpenList open;
  std::mt19937 rng(7);  // fixed seed: the reference below is computed independently by sorting
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<OpenKey> keys(500);
  for (NodeId i = 0; i < keys.size(); ++i) {
    keys[i] = {u(rng), u(rng)};
    open.push(i, keys[i]);
  }
  // Re-key a third of them (both directions) and remove a tenth.
  std::vector<bool> removed(keys.size(), false);
  for (NodeId i = 0; i < keys.size(); i += 3) {
    keys[i].f = u(rng);
    open.update(i, keys[i]);
  }
  for (NodeId i = 5; i < keys.size(); i += 10) {
    open.remove(i);
    removed[i] = true;
  }
  std::vector<NodeId> expected;
  for (NodeId i = 0; i < keys.size(); ++i) {
    if (!removed[i]) expected.push_back(i);
  }
  std::sort(expected.begin(), expected.end(), [&](NodeId a, NodeId b) {
    return keys[a] < keys[b] || (!(keys[b] < keys[a]) && a < b);
  });
  EXPECT_EQ(open.ordered(), expected);
  std::vector<NodeId> popped;
  while (!open.empty()) {
    const OpenKey k = open.topKey();
    const NodeId n = open.pop();
    EXPECT_FALSE(open.contains(n));
    if (!popped.empty()) {
      EXPECT_FALSE(k < keys[popped.back()]) << "heap order violated at " << popped.size();
    }
    popped.push_back(n);
  }
  EXPECT_EQ(popped.size(), expected.size());
}

TEST(OpenList, PushOfPresentNodeUpdatesItsKey) {
  OpenList open;
  open.push(1, {5.0, 0.0});
  open.push(2, {3.0, 0.0});
  open.push(1, {1.0, 0.0});
  EXPECT_EQ(open.size(), 2u);
  EXPECT_EQ(open.pop(), 1u);
  EXPECT_EQ(open.pop(), 2u);
  EXPECT_TRUE(open.empty());
}

}  // namespace
}  // namespace hyposcope::search
