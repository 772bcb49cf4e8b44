#include "LocalRetriangulation.h"

#include "Error.h"
#include "PositionOrder.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace pointdetail
{
namespace
{

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using ConstrainedTriangulation = CGAL::Constrained_Delaunay_triangulation_2<Kernel,
  CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_with_info_2<Index, Kernel>,
    CGAL::Constrained_triangulation_face_base_2<Kernel>>,
  CGAL::Exact_predicates_tag>;

using Triangle = std::array<Index, 3>;

constexpr int MaximumRings = 3;
constexpr int MaximumPasses = 8;
constexpr std::size_t MaximumRegionTriangles = 400; // (the checks below are quadratic in it)

double Cross(const Vector2& a, const Vector2& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

// Whether segments pq and rs, which share no end, meet (touching counts)
bool SegmentsMeet(const Vector2& p, const Vector2& q, const Vector2& r, const Vector2& s)
{
  const double d1 = Cross(s - r, p - r), d2 = Cross(s - r, q - r);
  const double d3 = Cross(q - p, r - p), d4 = Cross(q - p, s - p);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
  {
    return true;
  }
  auto within = [](const Vector2& a, const Vector2& b, const Vector2& x) {
    return std::min(a.x(), b.x()) <= x.x() && x.x() <= std::max(a.x(), b.x()) &&
      std::min(a.y(), b.y()) <= x.y() && x.y() <= std::max(a.y(), b.y());
  };
  return (d1 == 0 && within(r, s, p)) || (d2 == 0 && within(r, s, q)) ||
    (d3 == 0 && within(p, q, r)) || (d4 == 0 && within(p, q, s));
}

// Strictly inside the polygon (points on its boundary are not)
bool Inside(const std::vector<Vector2>& polygon, const Vector2& x)
{
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
  {
    const Vector2& a = polygon[i];
    const Vector2& b = polygon[j];
    if (Cross(b - a, x - a) == 0 && std::min(a.x(), b.x()) <= x.x() &&
      x.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= x.y() &&
      x.y() <= std::max(a.y(), b.y()))
    {
      return false;
    }
    if ((a.y() > x.y()) != (b.y() > x.y()) &&
      x.x() < (b.x() - a.x()) * (x.y() - a.y()) / (b.y() - a.y()) + a.x())
    {
      inside = !inside;
    }
  }
  return inside;
}

class Retriangulation
{
public:
  Retriangulation(const Points3& points, const Points3& normals, std::vector<Triangle>& triangles,
    const std::vector<char>& fixed)
    : Points(points)
    , Normals(normals)
    , Triangles(triangles)
    , Fixed(fixed)
  {
  }

  // One pass over the inverted triangles' clusters; the number of regions replaced.
  Index Pass()
  {
    SortTrianglesByPosition(this->Points, this->Triangles);
    this->IndexVertices();
    this->Removed.assign(this->Triangles.size(), 0);
    this->Added.clear();
    std::vector<char> seen(this->Triangles.size(), 0);
    Index replaced = 0;
    for (std::size_t t = 0; t < this->Triangles.size(); ++t)
    {
      if (seen[t] || !this->Inverted(this->Triangles[t]))
      {
        continue;
      }
      const std::vector<Index> cluster = this->Cluster(static_cast<Index>(t), seen);
      replaced += this->ReplaceAround(cluster) ? 1 : 0;
    }
    std::vector<Triangle> kept;
    for (std::size_t t = 0; t < this->Triangles.size(); ++t)
    {
      if (!this->Removed[t])
      {
        kept.push_back(this->Triangles[t]);
      }
    }
    kept.insert(kept.end(), this->Added.begin(), this->Added.end());
    this->Triangles = std::move(kept);
    return replaced;
  }

  Index CountInverted() const
  {
    return static_cast<Index>(std::count_if(this->Triangles.begin(), this->Triangles.end(),
      [&](const Triangle& t) { return this->Inverted(t); }));
  }

private:
  bool Inverted(const Triangle& t) const
  {
    return TurnsAgainstNormals(this->Points, this->Normals, t[0], t[1], t[2]);
  }

  void IndexVertices()
  {
    this->Around.assign(this->Points.size(), {});
    for (std::size_t t = 0; t < this->Triangles.size(); ++t)
    {
      for (const Index v : this->Triangles[t])
      {
        this->Around[static_cast<std::size_t>(v)].push_back(static_cast<Index>(t));
      }
    }
  }

  // the inverted triangles joined to `start` through shared corners
  std::vector<Index> Cluster(Index start, std::vector<char>& seen) const
  {
    std::vector<Index> cluster{ start };
    seen[static_cast<std::size_t>(start)] = 1;
    for (std::size_t k = 0; k < cluster.size(); ++k)
    {
      for (const Index v : this->Triangles[static_cast<std::size_t>(cluster[k])])
      {
        for (const Index t : this->Around[static_cast<std::size_t>(v)])
        {
          if (!seen[static_cast<std::size_t>(t)] &&
            this->Inverted(this->Triangles[static_cast<std::size_t>(t)]))
          {
            seen[static_cast<std::size_t>(t)] = 1;
            cluster.push_back(t);
          }
        }
      }
    }
    return cluster;
  }

  // the cluster's region, one ring wider than it, then wider, until one can be replaced
  bool ReplaceAround(const std::vector<Index>& cluster)
  {
    std::vector<Index> region = cluster;
    for (int ring = 1; ring <= MaximumRings; ++ring)
    {
      std::unordered_set<Index> inRegion(region.begin(), region.end());
      const std::vector<Index> inner = region;
      for (const Index t : inner)
      {
        for (const Index v : this->Triangles[static_cast<std::size_t>(t)])
        {
          for (const Index u : this->Around[static_cast<std::size_t>(v)])
          {
            if (inRegion.insert(u).second)
            {
              region.push_back(u);
            }
          }
        }
      }
      if (region.size() > MaximumRegionTriangles)
      {
        return false;
      }
      if (std::any_of(region.begin(), region.end(),
            [&](Index t) { return this->Removed[static_cast<std::size_t>(t)]; }))
      {
        return false; // (a region replaced in this pass overlaps: the next pass sees it anew)
      }
      std::sort(region.begin(), region.end());
      if (this->Replace(region))
      {
        return true;
      }
    }
    return false;
  }

  // The region's boundary loop (counter-clockwise, as its triangles are wound), empty when the
  // region is no disk.
  IndexList BoundaryOf(const std::vector<Index>& region, std::vector<Index>& vertices) const
  {
    std::unordered_map<std::uint64_t, int> directed;
    auto key = [](Index a, Index b) {
      return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
    };
    for (const Index t : region)
    {
      const Triangle& f = this->Triangles[static_cast<std::size_t>(t)];
      for (int k = 0; k < 3; ++k)
      {
        directed[key(f[static_cast<std::size_t>(k)], f[static_cast<std::size_t>((k + 1) % 3)])]++;
        vertices.push_back(f[static_cast<std::size_t>(k)]);
      }
    }
    // by position: the region's plane is summed in an order of the geometry
    std::sort(vertices.begin(), vertices.end(),
      [&](Index a, Index b) { return LowerByPosition(this->Points, a, b); });
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    std::unordered_map<Index, Index> next;
    std::size_t edges = 0, boundaryEdges = 0;
    for (const auto& [k, count] : directed)
    {
      const Index a = static_cast<Index>(k >> 32), b = static_cast<Index>(k & 0xffffffffu);
      edges += a < b || !directed.count(key(b, a)) ? 1 : 0;
      if (!directed.count(key(b, a)))
      {
        ++boundaryEdges;
        if (count != 1 || !next.emplace(a, b).second)
        {
          return {}; // an edge run twice, or a vertex the boundary passes twice
        }
      }
    }
    if (next.empty() ||
      static_cast<long>(vertices.size()) - static_cast<long>(edges) +
          static_cast<long>(region.size()) !=
        1)
    {
      return {};
    }
    Index start = next.begin()->first;
    for (const auto& [a, b] : next)
    {
      start = LowerByPosition(this->Points, a, start) ? a : start;
    }
    IndexList loop{ start };
    for (Index v = next.at(start); v != start; v = next.at(v))
    {
      if (loop.size() > boundaryEdges)
      {
        return {};
      }
      loop.push_back(v);
    }
    return loop.size() == boundaryEdges ? loop : IndexList{};
  }

  bool Replace(const std::vector<Index>& region)
  {
    std::vector<Index> vertices;
    const IndexList loop = this->BoundaryOf(region, vertices);
    if (loop.size() < 3)
    {
      return false;
    }
    // the region's plane, and its points in it
    Vector3 normal = Vector3::Zero();
    for (const Index v : vertices)
    {
      normal += this->Normals[static_cast<std::size_t>(v)];
    }
    if (!(normal.norm() > 0))
    {
      return false;
    }
    normal.normalize();
    const Vector3 e1 =
      (std::abs(normal.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY()).cross(normal).normalized();
    const Vector3 e2 = normal.cross(e1);
    auto flat = [&](Index v) {
      const Vector3& p = this->Points[static_cast<std::size_t>(v)];
      return Vector2(p.dot(e1), p.dot(e2));
    };
    std::vector<Vector2> polygon;
    double area = 0.0;
    for (const Index v : loop)
    {
      polygon.push_back(flat(v));
    }
    for (std::size_t i = 0; i < polygon.size(); ++i)
    {
      area += Cross(polygon[i], polygon[(i + 1) % polygon.size()]);
    }
    if (!(area > 0))
    {
      return false;
    }
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      for (std::size_t j = i + 2; j < n; ++j)
      {
        if ((j + 1) % n != i &&
          SegmentsMeet(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n]))
        {
          return false;
        }
      }
    }
    std::unordered_set<Index> onLoop(loop.begin(), loop.end());
    std::vector<Index> inner;
    for (const Index v : vertices)
    {
      if (!onLoop.count(v))
      {
        if (!Inside(polygon, flat(v)))
        {
          return false;
        }
        inner.push_back(v);
      }
    }
    std::sort(inner.begin(), inner.end(),
      [&](Index a, Index b) { return LowerByPosition(this->Points, a, b); });

    ConstrainedTriangulation cdt;
    std::vector<ConstrainedTriangulation::Vertex_handle> handles;
    for (const Index v : loop)
    {
      const Vector2 q = flat(v);
      handles.push_back(cdt.insert(Kernel::Point_2(q.x(), q.y())));
      handles.back()->info() = v;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      cdt.insert_constraint(handles[i], handles[(i + 1) % n]);
    }
    for (const Index v : inner)
    {
      const Vector2 q = flat(v);
      cdt.insert(Kernel::Point_2(q.x(), q.y()))->info() = v;
    }
    if (cdt.number_of_vertices() != vertices.size())
    {
      return false; // points that fall together in the plane, or constraints that cross
    }
    std::vector<Triangle> replacement;
    for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face)
    {
      const Vector2 centroid = (flat(face->vertex(0)->info()) + flat(face->vertex(1)->info()) +
                                 flat(face->vertex(2)->info())) /
        3.0;
      if (Inside(polygon, centroid))
      {
        replacement.push_back(
          { face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info() });
      }
    }
    if (replacement.size() != n + 2 * inner.size() - 2 ||
      !this->Fits(region, replacement, loop, onLoop))
    {
      return false;
    }
    const auto inverted = [&](const std::vector<Triangle>& ts) {
      return std::count_if(
        ts.begin(), ts.end(), [&](const Triangle& t) { return this->Inverted(t); });
    };
    std::vector<Triangle> old;
    for (const Index t : region)
    {
      old.push_back(this->Triangles[static_cast<std::size_t>(t)]);
    }
    if (inverted(replacement) >= inverted(old))
    {
      return false;
    }
    for (const Index t : region)
    {
      this->Removed[static_cast<std::size_t>(t)] = 1;
    }
    this->Added.insert(this->Added.end(), replacement.begin(), replacement.end());
    return true;
  }

  // no new inner edge joins two loop points of the disk or doubles an edge outside the region
  bool Fits(const std::vector<Index>& region, const std::vector<Triangle>& replacement,
    const IndexList& loop, const std::unordered_set<Index>& onLoop) const
  {
    std::unordered_set<std::uint64_t> sides;
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      sides.insert(EdgeKey(loop[i], loop[(i + 1) % loop.size()]));
    }
    for (const Triangle& t : replacement)
    {
      for (int k = 0; k < 3; ++k)
      {
        const Index a = t[static_cast<std::size_t>(k)],
                    b = t[static_cast<std::size_t>((k + 1) % 3)];
        if (!onLoop.count(a) || !onLoop.count(b) || sides.count(EdgeKey(a, b)))
        {
          continue;
        }
        if (this->Fixed[static_cast<std::size_t>(a)] && this->Fixed[static_cast<std::size_t>(b)])
        {
          return false;
        }
        for (const Index u : this->Around[static_cast<std::size_t>(a)])
        {
          const Triangle& f = this->Triangles[static_cast<std::size_t>(u)];
          if (!std::binary_search(region.begin(), region.end(), u) &&
            std::find(f.begin(), f.end(), b) != f.end())
          {
            return false;
          }
        }
      }
    }
    return true;
  }

  const Points3& Points;
  const Points3& Normals;
  std::vector<Triangle>& Triangles;
  const std::vector<char>& Fixed;
  std::vector<std::vector<Index>> Around; // the triangles at each point
  std::vector<char> Removed;
  std::vector<Triangle> Added;
};

} // namespace

bool TurnsAgainstNormals(const Points3& points, const Points3& normals, Index a, Index b, Index c)
{
  const Vector3& p = points[static_cast<std::size_t>(a)];
  const Vector3 n =
    (points[static_cast<std::size_t>(b)] - p).cross(points[static_cast<std::size_t>(c)] - p);
  const Vector3 up = normals[static_cast<std::size_t>(a)] + normals[static_cast<std::size_t>(b)] +
    normals[static_cast<std::size_t>(c)];
  return !(n.dot(up) > 0.0);
}

LocalRetriangulationReport RetriangulateInvertedRegions(const Points3& points,
  const Points3& normals, std::vector<std::array<Index, 3>>& triangles,
  const std::vector<char>& fixed)
{
  if (normals.size() != points.size() || fixed.size() != points.size())
  {
    throw Error("retriangulating needs a normal and a fixed flag per point");
  }
  Retriangulation retriangulation(points, normals, triangles, fixed);
  LocalRetriangulationReport report;
  report.InvertedBefore = retriangulation.CountInverted();
  for (int pass = 0; pass < MaximumPasses && retriangulation.CountInverted() > 0; ++pass)
  {
    const Index replaced = retriangulation.Pass();
    report.Regions += replaced;
    if (replaced == 0)
    {
      break;
    }
  }
  report.InvertedAfter = retriangulation.CountInverted();
  return report;
}

} // namespace pointdetail
