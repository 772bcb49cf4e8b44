#include "KdTree.h"
#include "NeighborGraph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace pointdetail;

TEST(KdTree, KNearestMatchesBruteForce)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  Points3 points(2000);
  for (auto& p : points)
  {
    p = Vector3(value(random), value(random), 0.1 * value(random));
  }
  KdTree3 tree(points);
  std::vector<KdTree3::Neighbor> found;
  for (int q = 0; q < 50; ++q)
  {
    const Vector3 query(value(random), value(random), value(random));
    tree.KNearest(query, 9, found);
    std::vector<double> all;
    for (const auto& p : points)
    {
      all.push_back((p - query).squaredNorm());
    }
    std::sort(all.begin(), all.end());
    ASSERT_EQ(found.size(), 9u);
    for (int k = 0; k < 9; ++k)
    {
      EXPECT_DOUBLE_EQ(found[k].SquaredDistance, all[k]);
    }
    EXPECT_DOUBLE_EQ(tree.Nearest(query).SquaredDistance, all[0]);
    std::vector<KdTree3::Neighbor> inside;
    tree.Radius(query, std::sqrt(0.5 * (all[20] + all[21])), inside);
    EXPECT_EQ(inside.size(), 21u);
  }
}

TEST(KdTree, ALargeTreeBuiltOverThreadsFindsTheNearestWithTiesByPosition)
{
  // 100,000 points (the top levels are built over the threads) on a whole-number grid, so that
  // many are equally near a query: the k nearest by brute force, equally near ones by position,
  // and the same from the points in the reverse order
  Points3 points;
  for (int j = 0; j < 250; ++j)
    for (int i = 0; i < 400; ++i)
      points.emplace_back(i, j, (i * 7 + j * 3) % 2);
  Points3 reversed(points.rbegin(), points.rend());
  const KdTree3 tree(points), other(reversed);
  std::mt19937 random(2);
  std::uniform_real_distribution<double> x(0.0, 400.0), y(0.0, 250.0);
  std::vector<KdTree3::Neighbor> found, again;
  for (int q = 0; q < 200; ++q)
  {
    // (every other query on a grid point or halfway between two: exact ties)
    const Vector3 query = q % 2 ? Vector3(std::floor(x(random)) + 0.5, std::floor(y(random)), 0.5)
                                : Vector3(x(random), y(random), 0.5);
    std::vector<Index> all(points.size());
    std::iota(all.begin(), all.end(), 0);
    std::sort(all.begin(), all.end(), [&](Index a, Index b) {
      const double da = (points[a] - query).squaredNorm(), db = (points[b] - query).squaredNorm();
      return da != db ? da < db
                      : std::lexicographical_compare(points[a].data(), points[a].data() + 3,
                          points[b].data(), points[b].data() + 3);
    });
    tree.KNearest(query, 11, found);
    other.KNearest(query, 11, again);
    ASSERT_EQ(found.size(), 11u);
    ASSERT_EQ(again.size(), 11u);
    for (std::size_t k = 0; k < 11; ++k)
    {
      EXPECT_EQ(found[k].Index, all[k]) << "query " << q << ", neighbour " << k;
      EXPECT_EQ(reversed[again[k].Index], points[found[k].Index]);
    }
  }
}

TEST(NeighborGraph, IsSymmetricWithoutSelfLoops)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  Points3 points(500);
  for (auto& p : points)
  {
    p = Vector3(value(random), value(random), 0.0);
  }
  const NeighborGraph graph = NeighborGraph::KNearest(points, 6);
  for (Index i = 0; i < graph.NumberOfVertices(); ++i)
  {
    EXPECT_GE(graph.Degree(i), 6);
    for (Index e = graph.Offsets[i]; e < graph.Offsets[i + 1]; ++e)
    {
      const Index j = graph.Targets[e];
      EXPECT_NE(i, j);
      const auto begin = graph.Targets.begin() + graph.Offsets[j];
      const auto end = graph.Targets.begin() + graph.Offsets[j + 1];
      EXPECT_NE(std::find(begin, end, i), end);
      EXPECT_NEAR(graph.Lengths[e], (points[i] - points[j]).norm(), 1e-15);
    }
  }
  std::vector<Index> labels;
  EXPECT_EQ(graph.ConnectedComponents(labels), 1);
}
