#include "NormalEstimation.h"

#include "KdTree.h"
#include "Parallel.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <queue>

namespace pointdetail
{

Points3 EstimateNormals(const Points3& points, int k, const NeighborGraph& graph)
{
  const std::size_t n = points.size();
  Points3 normals(n, Vector3::UnitZ());
  KdTree3 tree(points);
  const std::size_t kk = static_cast<std::size_t>(std::max(3, k));
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    std::vector<KdTree3::Neighbor> found;
    for (std::size_t i = begin; i < end; ++i)
    {
      tree.KNearest(points[i], kk, found);
      Vector3 mean = Vector3::Zero();
      for (const auto& nb : found)
      {
        mean += points[nb.Index];
      }
      mean /= static_cast<double>(found.size());
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      for (const auto& nb : found)
      {
        const Vector3 d = points[nb.Index] - mean;
        covariance += d * d.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
      normals[i] = solver.eigenvectors().col(0).normalized();
    }
  });
  // start every component pointing towards +x
  OrientNormals(points, graph, normals);
  return normals;
}

void OrientNormals(const Points3& points, const NeighborGraph& graph, Points3& normals)
{
  const Index n = static_cast<Index>(points.size());
  std::vector<char> done(points.size(), 0);
  std::vector<Index> labels;
  const Index components = graph.ConnectedComponents(labels);
  std::vector<Index> start(components, -1);
  for (Index i = 0; i < n; ++i)
  {
    Index& s = start[labels[i]];
    if (s < 0 || points[i].x() > points[s].x())
    {
      s = i;
    }
  }
  // Prim's algorithm on the weight 1 - |n_i . n_j|: orientation flows first through the
  // neighbours whose normals agree best, so it does not jump across sharp creases.
  using Item = std::pair<double, std::pair<Index, Index>>; // cost, (vertex, parent)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (Index c = 0; c < components; ++c)
  {
    const Index s = start[c];
    if (normals[s].x() < 0)
    {
      normals[s] = -normals[s];
    }
    queue.push({ 0.0, { s, -1 } });
    while (!queue.empty())
    {
      const auto [cost, edge] = queue.top();
      queue.pop();
      const auto [v, parent] = edge;
      if (done[v])
      {
        continue;
      }
      done[v] = 1;
      if (parent >= 0 && normals[v].dot(normals[parent]) < 0)
      {
        normals[v] = -normals[v];
      }
      for (Index e = graph.Offsets[v]; e < graph.Offsets[v + 1]; ++e)
      {
        const Index w = graph.Targets[e];
        if (!done[w])
        {
          queue.push({ 1.0 - std::abs(normals[v].dot(normals[w])), { w, v } });
        }
      }
    }
  }
}

} // namespace pointdetail
