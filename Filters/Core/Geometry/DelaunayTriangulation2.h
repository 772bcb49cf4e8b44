// PointDetail core: the 2D Delaunay triangulation of parameters (CGAL), each vertex carrying
// the index of its point. Shared by the checks and interpolations that work in the parameter
// domain.
#pragma once

#include "Types.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <tuple>
#include <vector>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace pointdetail
{

using DelaunayKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using DelaunayTriangulation2 = CGAL::Delaunay_triangulation_2<DelaunayKernel,
  CGAL::Triangulation_data_structure_2<
    CGAL::Triangulation_vertex_base_with_info_2<Index, DelaunayKernel>>>;

/// The Delaunay triangulation of `uv` (of the points `which` of it, when given), vertex info =
/// index into `uv` (coincident parameters keep one vertex, the first in `which`'s order). The
/// points go in one at a time along a Z-order curve of the parameters: CGAL's range insertion
/// shuffles at random, and where parameters are cocircular the triangulation then depends on
/// that order; this one depends on the parameters alone, so that every run, every process and
/// every order of the input gives the same triangulation.
inline void TriangulateParameters(
  const Points2& uv, DelaunayTriangulation2& triangulation, const IndexList* which = nullptr)
{
  const std::size_t count = which ? which->size() : uv.size();
  auto at = [&](std::size_t k) { return which ? (*which)[k] : static_cast<Index>(k); };
  double lo[2] = { std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[2] = { -lo[0], -lo[1] };
  for (std::size_t k = 0; k < count; ++k)
  {
    const Vector2& p = uv[static_cast<std::size_t>(at(k))];
    for (int c = 0; c < 2; ++c)
    {
      lo[c] = std::min(lo[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }
  }
  auto zorder = [&](const Vector2& p) {
    std::uint64_t key = 0;
    for (int c = 0; c < 2; ++c)
    {
      const double t = hi[c] > lo[c] ? (p[c] - lo[c]) / (hi[c] - lo[c]) : 0.0;
      const auto q = static_cast<std::uint64_t>(std::clamp(t, 0.0, 1.0) * 2097151.0);
      for (int bit = 0; bit < 21; ++bit)
      {
        key |= ((q >> bit) & 1u) << (2 * bit + c);
      }
    }
    return key;
  };
  struct Site
  {
    std::uint64_t Key;
    double U, V;
    std::size_t Order; // position in `which`: the first of coincident parameters wins
    Index Point;
    bool operator<(const Site& o) const
    {
      return std::tie(this->Key, this->U, this->V, this->Order) <
        std::tie(o.Key, o.U, o.V, o.Order);
    }
  };
  std::vector<Site> sites;
  sites.reserve(count);
  for (std::size_t k = 0; k < count; ++k)
  {
    const Vector2& p = uv[static_cast<std::size_t>(at(k))];
    sites.push_back({ zorder(p), p.x(), p.y(), k, at(k) });
  }
  std::sort(sites.begin(), sites.end());
  DelaunayTriangulation2::Vertex_handle last;
  for (const Site& site : sites)
  {
    const std::size_t before = triangulation.number_of_vertices();
    const DelaunayKernel::Point_2 p(site.U, site.V);
    const auto v =
      last != nullptr ? triangulation.insert(p, last->face()) : triangulation.insert(p);
    if (triangulation.number_of_vertices() > before)
    {
      v->info() = site.Point;
    }
    last = v;
  }
}

/// The finite triangles of the Delaunay triangulation of `uv` (of the points `which` of it,
/// when given), as triples of its indices, counter-clockwise.
inline std::vector<std::array<Index, 3>> TriangulatedParameters(
  const Points2& uv, const IndexList* which = nullptr)
{
  DelaunayTriangulation2 triangulation;
  TriangulateParameters(uv, triangulation, which);
  std::vector<std::array<Index, 3>> triangles;
  triangles.reserve(2 * uv.size());
  for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end();
       ++face)
  {
    triangles.push_back(
      { face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info() });
  }
  return triangles;
}

} // namespace pointdetail
