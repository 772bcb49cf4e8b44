#include "NeighborGraph.h"

#include "KdTree.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pointdetail
{

NeighborGraph NeighborGraph::KNearest(const Points3& points, int k)
{
  const Index n = static_cast<Index>(points.size());
  const std::size_t kk = static_cast<std::size_t>(std::max(1, k));
  KdTree3 tree(points);

  // directed k-nearest lists, then symmetrised through an edge list sorted by source
  std::vector<Index> directed(static_cast<std::size_t>(n) * kk, -1);
  ParallelFor(0, static_cast<std::size_t>(n), [&](std::size_t begin, std::size_t end) {
    std::vector<KdTree3::Neighbor> found;
    for (std::size_t i = begin; i < end; ++i)
    {
      tree.KNearest(points[i], kk + 1, found);
      std::size_t written = 0;
      for (const auto& nb : found)
      {
        if (nb.Index != static_cast<Index>(i) && written < kk)
        {
          directed[i * kk + written++] = nb.Index;
        }
      }
    }
  });

  std::vector<std::pair<Index, Index>> edges;
  edges.reserve(directed.size());
  for (Index i = 0; i < n; ++i)
  {
    for (std::size_t a = 0; a < kk; ++a)
    {
      const Index j = directed[static_cast<std::size_t>(i) * kk + a];
      if (j >= 0)
      {
        edges.emplace_back(i, j);
      }
    }
  }
  return FromEdges(points, std::move(edges));
}

NeighborGraph NeighborGraph::FromEdges(
  const Points3& points, std::vector<std::pair<Index, Index>> edges)
{
  const std::size_t count = edges.size();
  for (std::size_t e = 0; e < count; ++e)
  {
    edges.emplace_back(edges[e].second, edges[e].first);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  NeighborGraph graph;
  graph.Offsets.assign(points.size() + 1, 0);
  graph.Targets.resize(edges.size());
  graph.Lengths.resize(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    graph.Offsets[edges[e].first + 1]++;
    graph.Targets[e] = edges[e].second;
    graph.Lengths[e] = (points[edges[e].first] - points[edges[e].second]).norm();
  }
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    graph.Offsets[i + 1] += graph.Offsets[i];
  }
  return graph;
}

Index NeighborGraph::ConnectedComponents(std::vector<Index>& labels) const
{
  const Index n = this->NumberOfVertices();
  labels.assign(static_cast<std::size_t>(n), -1);
  Index count = 0;
  std::vector<Index> stack;
  for (Index start = 0; start < n; ++start)
  {
    if (labels[static_cast<std::size_t>(start)] >= 0)
    {
      continue;
    }
    labels[static_cast<std::size_t>(start)] = count;
    stack.push_back(start);
    while (!stack.empty())
    {
      const Index v = stack.back();
      stack.pop_back();
      for (Index e = this->Offsets[static_cast<std::size_t>(v)];
           e < this->Offsets[static_cast<std::size_t>(v) + 1]; ++e)
      {
        const Index w = this->Targets[static_cast<std::size_t>(e)];
        if (labels[static_cast<std::size_t>(w)] < 0)
        {
          labels[static_cast<std::size_t>(w)] = count;
          stack.push_back(w);
        }
      }
    }
    ++count;
  }
  return count;
}

} // namespace pointdetail
