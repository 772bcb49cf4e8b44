#include "KdTree.h"
#include "NeighborGraph.h"

#include <gtest/gtest.h>

#include <algorithm>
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
