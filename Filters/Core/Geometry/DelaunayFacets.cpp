#include "DelaunayFacets.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pointdetail
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<Index, Kernel>;
using CellBase = CGAL::Triangulation_cell_base_with_info_3<std::size_t, Kernel,
  CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using DataStructure = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Triangulation3 = CGAL::Delaunay_triangulation_3<Kernel, DataStructure>;

Vector3 ToVector(const Kernel::Point_3& p)
{
  return Vector3(p.x(), p.y(), p.z());
}

// The centre of the circle through a, b, c, or nothing when they are (nearly) on one line.
bool Circumcenter(
  const Vector3& a, const Vector3& b, const Vector3& c, Vector3& center, Vector3& normal)
{
  const Vector3 u = b - a;
  const Vector3 v = c - a;
  const Vector3 w = u.cross(v);
  const double w2 = w.squaredNorm();
  if (!(w2 > 1e-24 * u.squaredNorm() * v.squaredNorm()))
  {
    return false;
  }
  center = a + (v.squaredNorm() * w.cross(u) + u.squaredNorm() * v.cross(w)) / (2.0 * w2);
  normal = w / std::sqrt(w2);
  return true;
}
} // namespace

DelaunayFacets::DelaunayFacets(const Points3& points)
{
  if (points.size() < 4)
  {
    return;
  }
  std::vector<std::pair<Kernel::Point_3, Index>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    input.emplace_back(
      Kernel::Point_3(points[i].x(), points[i].y(), points[i].z()), static_cast<Index>(i));
  }
  Triangulation3 triangulation(input.begin(), input.end());
  if (triangulation.dimension() < 3)
  {
    return;
  }
  // each tetrahedron's circumcentre, from its corners in the order of their numbers: the
  // triangulation's own order of a cell's corners follows its insertion history, and the
  // radii must not differ in their last bits with it (the front breaks ties by them)
  std::vector<Vector3> centers;
  centers.reserve(triangulation.number_of_finite_cells());
  for (auto cell = triangulation.finite_cells_begin(); cell != triangulation.finite_cells_end();
       ++cell)
  {
    std::array<std::pair<Index, Kernel::Point_3>, 4> corners;
    for (int k = 0; k < 4; ++k)
    {
      corners[static_cast<std::size_t>(k)] = { cell->vertex(k)->info(), cell->vertex(k)->point() };
    }
    std::sort(corners.begin(), corners.end(),
      [](const auto& p, const auto& q) { return p.first < q.first; });
    cell->info() = centers.size();
    centers.push_back(ToVector(CGAL::circumcenter(
      corners[0].second, corners[1].second, corners[2].second, corners[3].second)));
  }
  auto centerOf = [&](Triangulation3::Cell_handle cell) { return centers[cell->info()]; };
  FacetList.reserve(triangulation.number_of_finite_facets());
  for (auto facet = triangulation.finite_facets_begin(); facet != triangulation.finite_facets_end();
       ++facet)
  {
    const auto cell = facet->first;
    const int opposite = facet->second;
    std::array<Index, 3> corners{};
    for (int k = 0, j = 0; k < 4; ++k)
    {
      if (k != opposite)
      {
        corners[static_cast<std::size_t>(j++)] = cell->vertex(k)->info();
      }
    }
    std::sort(corners.begin(), corners.end());
    const Vector3& a = points[static_cast<std::size_t>(corners[0])];
    const Vector3& b = points[static_cast<std::size_t>(corners[1])];
    const Vector3& c = points[static_cast<std::size_t>(corners[2])];
    Vector3 center, normal;
    if (!Circumcenter(a, b, c, center, normal))
    {
      continue;
    }
    // The empty balls through the corners have their centres on the facet's Voronoi edge, the
    // part of the line centre + t normal between the circumcentres of its two tetrahedra (a ray
    // out of the hull for a hull facet); the smallest is the one nearest t = 0.
    double low = -std::numeric_limits<double>::infinity();
    double high = std::numeric_limits<double>::infinity();
    const auto other = cell->neighbor(opposite);
    const bool innerFinite = !triangulation.is_infinite(cell);
    const bool outerFinite = !triangulation.is_infinite(other);
    if (innerFinite && outerFinite)
    {
      const double t1 = (centerOf(cell) - center).dot(normal);
      const double t2 = (centerOf(other) - center).dot(normal);
      low = std::min(t1, t2);
      high = std::max(t1, t2);
    }
    else
    {
      const auto inside = innerFinite ? cell : other;
      const int apexIndex = innerFinite ? opposite : other->index(cell);
      const Vector3 apex = ToVector(inside->vertex(apexIndex)->point());
      const Vector3 outward = (apex - center).dot(normal) > 0.0 ? Vector3(-normal) : normal;
      const double t = (centerOf(inside) - center).dot(outward);
      low = t;
      high = std::numeric_limits<double>::infinity();
    }
    const double nearest = low > 0.0 ? low : (high < 0.0 ? high : 0.0);
    const double radius = std::sqrt((a - center).squaredNorm() + nearest * nearest);
    FacetList.push_back({ corners, radius });
  }
  // at each edge its facets, grouped by the edge's smaller corner (the facets' own order, the
  // triangulation's, matters to no one: the front chooses among them by radius and corners)
  EdgeOffsets.assign(points.size() + 1, 0);
  auto edge = [&](const std::array<Index, 3>& corners, int k) {
    return std::make_pair(corners[static_cast<std::size_t>(k == 2 ? 1 : 0)],
      corners[static_cast<std::size_t>(k == 0 ? 1 : 2)]);
  };
  for (const DelaunayFacet& facet : FacetList)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++EdgeOffsets[static_cast<std::size_t>(edge(facet.Corners, k).first) + 1];
    }
  }
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    EdgeOffsets[v + 1] += EdgeOffsets[v];
  }
  EdgeFacets.resize(static_cast<std::size_t>(EdgeOffsets.back()));
  std::vector<std::size_t> filled(EdgeOffsets.begin(), EdgeOffsets.end() - 1);
  for (std::size_t f = 0; f < FacetList.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const auto [lo, hi] = edge(FacetList[f].Corners, k);
      EdgeFacets[filled[static_cast<std::size_t>(lo)]++] = { hi, static_cast<std::uint32_t>(f) };
    }
  }
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    std::sort(EdgeFacets.begin() + static_cast<std::ptrdiff_t>(EdgeOffsets[v]),
      EdgeFacets.begin() + static_cast<std::ptrdiff_t>(EdgeOffsets[v + 1]));
  }
}

std::pair<const DelaunayFacets::EdgeFacet*, const DelaunayFacets::EdgeFacet*> DelaunayFacets::At(
  Index a, Index b) const
{
  const auto lo = static_cast<std::size_t>(std::min(a, b));
  const Index hi = std::max(a, b);
  const EdgeFacet* begin = EdgeFacets.data() + EdgeOffsets[lo];
  const EdgeFacet* end = EdgeFacets.data() + EdgeOffsets[lo + 1];
  const EdgeFacet* first = std::lower_bound(begin, end, EdgeFacet(hi, 0));
  const EdgeFacet* last = first;
  while (last != end && last->first == hi)
  {
    ++last;
  }
  return { first, last };
}

} // namespace pointdetail
