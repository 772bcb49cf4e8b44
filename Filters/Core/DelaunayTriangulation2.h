// PointDetail core: the 2D Delaunay triangulation of parameters (CGAL), each vertex carrying
// the index of its point. Shared by the checks and interpolations that work in the parameter
// domain.
#pragma once

#include "Types.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

namespace pointdetail
{

using DelaunayKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using DelaunayTriangulation2 = CGAL::Delaunay_triangulation_2<DelaunayKernel,
  CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_with_info_2<Index, DelaunayKernel>>>;

/// The Delaunay triangulation of `uv`, vertex info = index into `uv` (coincident parameters
/// keep one vertex).
inline void TriangulateParameters(const Points2& uv, DelaunayTriangulation2& triangulation)
{
  std::vector<std::pair<DelaunayKernel::Point_2, Index>> sites;
  sites.reserve(uv.size());
  for (std::size_t i = 0; i < uv.size(); ++i)
  {
    sites.emplace_back(DelaunayKernel::Point_2(uv[i].x(), uv[i].y()), static_cast<Index>(i));
  }
  triangulation.insert(sites.begin(), sites.end());
}

} // namespace pointdetail
