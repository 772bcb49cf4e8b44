#include "LocalDelaunayGraph.h"

#include "Error.h"
#include "KdTree.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pointdetail
{

std::vector<int> DelaunayNeighborsOfOrigin(const Points2& q)
{
  // Edge (0, p) is Delaunay when some circle through 0 and p has no other point inside. The
  // centres of those circles are c(t) = p/2 + t perp(p); point q stays outside when
  // |q|^2 - 2 c(t).q >= 0, a half-line of t. The edge exists when the half-lines intersect.
  std::vector<int> ring;
  const int n = static_cast<int>(q.size());
  for (int j = 0; j < n; ++j)
  {
    const Vector2& p = q[j];
    const double p2 = p.squaredNorm();
    if (!(p2 > 0))
    {
      continue;
    }
    const Vector2 mid = 0.5 * p;
    const Vector2 perp(-p.y(), p.x());
    double lower = -std::numeric_limits<double>::infinity();
    double upper = std::numeric_limits<double>::infinity();
    bool blocked = false;
    for (int i = 0; i < n && !blocked; ++i)
    {
      if (i == j)
      {
        continue;
      }
      const double a = 2.0 * perp.dot(q[i]);
      const double b = q[i].squaredNorm() - 2.0 * mid.dot(q[i]);
      // constraint: t * a <= b
      const double scale = 1e-12 * p2;
      if (std::abs(a) <= scale)
      {
        blocked = b < -scale; // q on the line through 0 and p, between them
      }
      else if (a > 0)
      {
        upper = std::min(upper, b / a);
      }
      else
      {
        lower = std::max(lower, b / a);
      }
      blocked = blocked || lower > upper;
    }
    if (!blocked)
    {
      ring.push_back(j);
    }
  }
  return ring;
}

namespace
{

// The k nearest points of a point projected into its tangent plane, and its Delaunay ring
// among them. One per thread: it keeps its buffers.
struct RingBuilder
{
  RingBuilder(const Points3& points, const Points3& normals, const KdTree3& tree, std::size_t k)
    : Points(points)
    , Normals(normals)
    , Tree(tree)
    , K(k)
  {
  }

  /// Positions in Ids / Projected of the ring of point i.
  std::vector<int> Ring(std::size_t i)
  {
    this->Tree.KNearest(this->Points[i], this->K + 1, this->Found);
    const Vector3& normal = this->Normals[i];
    const Vector3 e1 = normal.unitOrthogonal();
    const Vector3 e2 = normal.cross(e1);
    this->Projected.clear();
    this->Ids.clear();
    for (const auto& nb : this->Found)
    {
      // a neighbour facing away lies on another sheet of the surface (the other lip of a
      // mouth, the far side of a thin part): joining them would fold the map across the gap
      if (nb.Index == static_cast<Index>(i) || this->Normals[nb.Index].dot(normal) <= 0.0)
      {
        continue;
      }
      const Vector3 d = this->Points[nb.Index] - this->Points[i];
      this->Projected.emplace_back(d.dot(e1), d.dot(e2));
      this->Ids.push_back(nb.Index);
    }
    return DelaunayNeighborsOfOrigin(this->Projected);
  }

  const Points3& Points;
  const Points3& Normals;
  const KdTree3& Tree;
  const std::size_t K;
  std::vector<KdTree3::Neighbor> Found;
  Points2 Projected;
  std::vector<Index> Ids;
};

} // namespace

NeighborGraph LocalDelaunayGraph(const Points3& points, const Points3& normals, int k)
{
  const std::size_t n = points.size();
  if (normals.size() != n)
  {
    throw Error("the local Delaunay graph needs a normal per point");
  }
  const std::size_t kk = static_cast<std::size_t>(std::max(3, k));
  const KdTree3 tree(points);
  std::vector<std::vector<Index>> rings(n);
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    RingBuilder builder(points, normals, tree, kk);
    for (std::size_t i = begin; i < end; ++i)
    {
      for (int r : builder.Ring(i))
      {
        rings[i].push_back(builder.Ids[r]);
      }
    }
  });

  std::vector<std::pair<Index, Index>> edges;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (Index j : rings[i])
    {
      edges.emplace_back(static_cast<Index>(i), j);
    }
  }
  return NeighborGraph::FromEdges(points, std::move(edges));
}

ConvexWeights MeanValueRingWeights(const Points3& points, const Points3& normals, int k)
{
  const std::size_t n = points.size();
  if (normals.size() != n)
  {
    throw Error("the ring weights need a normal per point");
  }
  const std::size_t kk = static_cast<std::size_t>(std::max(3, k));
  const KdTree3 tree(points);
  std::vector<std::vector<std::pair<Index, double>>> rows(n);
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    RingBuilder builder(points, normals, tree, kk);
    for (std::size_t i = begin; i < end; ++i)
    {
      std::vector<int> ring = builder.Ring(i);
      const Points2& projected = builder.Projected;
      const std::vector<Index>& ids = builder.Ids;
      std::sort(ring.begin(), ring.end(), [&](int a, int b) {
        return std::atan2(projected[a].y(), projected[a].x()) <
          std::atan2(projected[b].y(), projected[b].x());
      });
      const std::size_t r = ring.size();
      std::vector<double> angle(r), weight(r, 0.0);
      double largest = 0.0;
      for (std::size_t a = 0; a < r; ++a)
      {
        const Vector2& p = projected[ring[a]];
        const Vector2& q = projected[ring[(a + 1) % r]];
        angle[a] = std::atan2(p.x() * q.y() - p.y() * q.x(), p.dot(q));
        if (angle[a] < 0)
        {
          angle[a] += 2 * M_PI;
        }
        largest = std::max(largest, angle[a]);
      }
      const bool surrounded = r >= 3 && largest < M_PI * (1.0 - 1e-6);
      double total = 0.0;
      for (std::size_t a = 0; a < r; ++a)
      {
        if (surrounded)
        {
          const double before = angle[(a + r - 1) % r];
          weight[a] = (std::tan(before / 2) + std::tan(angle[a] / 2)) /
            std::max(projected[ring[a]].norm(), 1e-300);
        }
        else
        {
          weight[a] = 1.0 / std::max((points[ids[ring[a]]] - points[i]).norm(), 1e-300);
        }
        total += weight[a];
      }
      for (std::size_t a = 0; a < r; ++a)
      {
        rows[i].emplace_back(ids[ring[a]], weight[a] / total);
      }
    }
  });
  ConvexWeights result;
  result.Offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (const auto& [j, w] : rows[i])
    {
      result.Targets.push_back(j);
      result.Weights.push_back(w);
    }
    result.Offsets[i + 1] = static_cast<Index>(result.Targets.size());
  }
  return result;
}

} // namespace pointdetail
