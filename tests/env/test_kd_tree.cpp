// KdTree: its k nearest are a brute-force sort by (squared distance, index),
// on random, duplicate and collinear points.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "env/kd_tree.hpp"
#include "env/rng.hpp"

namespace mrta {
namespace {

std::vector<KdTree::Neighbour> brute_force(const Points& points, double x, double y, int k, int exclude) {
  std::vector<KdTree::Neighbour> all;
  for (int i = 0; i < points.rows(); ++i)
    if (i != exclude) all.push_back({squared_distance(x, y, points(i, 0), points(i, 1)), i});
  std::sort(all.begin(), all.end(), [](const KdTree::Neighbour& a, const KdTree::Neighbour& b) {
    return a.squared_distance < b.squared_distance || (a.squared_distance == b.squared_distance && a.index < b.index);
  });
  all.resize(std::min<std::size_t>(all.size(), static_cast<std::size_t>(std::max(k, 0))));
  return all;
}

// Every point's k nearest (itself excluded), and those of a few points off the set.
void expect_brute_force(const Points& points, int k) {
  const KdTree tree(points);
  ASSERT_EQ(tree.size(), points.rows());
  std::vector<KdTree::Neighbour> found;
  auto check = [&](double x, double y, int exclude) {
    tree.nearest(x, y, k, exclude, found);
    const auto expected = brute_force(points, x, y, k, exclude);
    ASSERT_EQ(found.size(), expected.size()) << "query (" << x << ", " << y << "), k " << k;
    for (std::size_t s = 0; s < found.size(); ++s) {
      EXPECT_EQ(found[s].index, expected[s].index) << "query (" << x << ", " << y << "), k " << k << ", rank " << s;
      EXPECT_EQ(found[s].squared_distance, expected[s].squared_distance);
    }
  };
  for (int i = 0; i < points.rows(); ++i) check(points(i, 0), points(i, 1), i);
  Pcg64 rng(7);
  for (int q = 0; q < 20; ++q) check(2.0 * rng.uniform() - 0.5, 2.0 * rng.uniform() - 0.5, -1);
}

Points uniform(int n, std::uint64_t seed) {
  Pcg64 rng(seed);
  Points points(n, 2);
  for (int i = 0; i < n; ++i) points.row(i) << rng.uniform(), rng.uniform();
  return points;
}

TEST(KdTree, NearestAreTheBruteForceOrderOnRandomPoints) {
  for (const int n : {1, 2, 9, 50, 700})
    for (const int k : {0, 1, 5, 10, 16}) expect_brute_force(uniform(n, static_cast<std::uint64_t>(n)), k);
}

TEST(KdTree, AskingForMoreThanThereAreGivesEveryOtherPoint) {
  const Points points = uniform(12, 3);
  const KdTree tree(points);
  std::vector<KdTree::Neighbour> found;
  tree.nearest(4, 100, found);
  EXPECT_EQ(found.size(), 11u);
  tree.nearest(0.5, 0.5, 100, -1, found);
  EXPECT_EQ(found.size(), 12u);
  const KdTree empty{Points(0, 2)};
  empty.nearest(0.0, 0.0, 3, -1, found);
  EXPECT_TRUE(found.empty());
}

TEST(KdTree, DuplicatesTieByIndex) {
  // 300 points on 7 distinct sites, and one site holding every point.
  Pcg64 rng(11);
  Points sites = uniform(7, 5), points(300, 2);
  for (int i = 0; i < 300; ++i) points.row(i) = sites.row(static_cast<int>(rng.below(7)));
  for (const int k : {1, 10, 60}) expect_brute_force(points, k);
  Points same(200, 2);
  same.setConstant(0.25);
  for (const int k : {1, 10}) expect_brute_force(same, k);
}

TEST(KdTree, CollinearAndGridPoints) {
  Points line(250, 2), column(250, 2), grid(400, 2);
  for (int i = 0; i < 250; ++i) {
    line.row(i) << (i * 37) % 250 * 0.5, 3.0;  // equal gaps, shuffled order
    column.row(i) << -1.0, (i % 25) * 0.1;      // ten copies of 25 points
  }
  for (int i = 0; i < 400; ++i) grid.row(i) << i % 20, i / 20;  // many equal distances
  for (const int k : {1, 2, 10}) {
    expect_brute_force(line, k);
    expect_brute_force(column, k);
    expect_brute_force(grid, k);
  }
}

}  // namespace
}  // namespace mrta

namespace mrta {

// A nearest-neighbour walk: each step the nearest point not yet removed,
// exactly as a brute-force scan over the points left picks it.
TEST(KdTree, RemovedPointsAreLeftOut) {
  for (const double duplicates : {0.0, 0.5}) {
    Pcg64 rng(13);
    Points points(600, 2);
    for (int i = 0; i < 600; ++i) {
      if (i > 0 && rng.uniform() < duplicates)
        points.row(i) = points.row(static_cast<int>(rng.below(static_cast<std::uint64_t>(i))));
      else
        points.row(i) << rng.uniform(), rng.uniform();
    }
    KdTree tree(points);
    std::vector<unsigned char> left(600, 1);
    std::vector<KdTree::Neighbour> found;
    int here = 0;
    for (int step = 1; step < 600; ++step) {
      tree.remove(here);
      tree.remove(here);  // twice: no effect
      left[static_cast<std::size_t>(here)] = 0;
      tree.nearest(points(here, 0), points(here, 1), 3, -1, found);
      KdTree::Neighbour best{0.0, -1};
      int count = 0;
      for (int i = 0; i < 600; ++i) {
        if (!left[static_cast<std::size_t>(i)]) continue;
        ++count;
        const double d = squared_distance(points(here, 0), points(here, 1), points(i, 0), points(i, 1));
        if (best.index < 0 || d < best.squared_distance) best = {d, i};
      }
      ASSERT_EQ(found.size(), static_cast<std::size_t>(std::min(count, 3))) << "step " << step;
      ASSERT_EQ(found.front().index, best.index) << "step " << step;
      here = best.index;
    }
    tree.remove(here);
    tree.nearest(0.5, 0.5, 3, -1, found);
    EXPECT_TRUE(found.empty());
  }
}

}  // namespace mrta
