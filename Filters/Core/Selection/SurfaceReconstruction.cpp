#include "SurfaceReconstruction.h"

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <numeric>
#include <tuple>
#include <utility>

namespace pointdetail
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Advancing_front_surface_reconstruction_vertex_base_3<Kernel>;
using CellBase = CGAL::Advancing_front_surface_reconstruction_cell_base_3<Kernel>;
using Triangulation3 =
  CGAL::Delaunay_triangulation_3<Kernel, CGAL::Triangulation_data_structure_3<VertexBase, CellBase>>;
using Reconstruction = CGAL::Advancing_front_surface_reconstruction<Triangulation3>;

// The front winds each connected part of the surface one way, but which way varies from run to
// run (it starts from a facet found in an order of memory addresses). Each part is turned so
// that its face with the smallest corners, (a, b, c) with a smallest, has b < c. `faces` start
// at their smallest corner.
void WindDeterministically(std::vector<std::array<Index, 3>>& faces)
{
  std::vector<std::pair<std::pair<Index, Index>, std::size_t>> edges;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index a = faces[f][static_cast<std::size_t>(k)];
      const Index b = faces[f][static_cast<std::size_t>((k + 1) % 3)];
      edges.push_back({ { std::min(a, b), std::max(a, b) }, f });
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::size_t> part(faces.size());
  std::iota(part.begin(), part.end(), std::size_t(0));
  auto find = [&](std::size_t f) {
    while (part[f] != f)
    {
      f = part[f] = part[part[f]];
    }
    return f;
  };
  for (std::size_t k = 0; k + 1 < edges.size(); ++k)
  {
    if (edges[k].first == edges[k + 1].first)
    {
      part[find(edges[k].second)] = find(edges[k + 1].second);
    }
  }
  std::vector<std::size_t> smallest(faces.size(), faces.size());
  auto sortedCorners = [&](std::size_t f) {
    std::array<Index, 3> t = faces[f];
    std::sort(t.begin(), t.end());
    return t;
  };
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    std::size_t& s = smallest[find(f)];
    s = s == faces.size() || sortedCorners(f) < sortedCorners(s) ? f : s;
  }
  std::vector<char> turn(faces.size(), 0);
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    const std::array<Index, 3>& first = faces[smallest[find(f)]];
    turn[f] = first[1] > first[2] ? 1 : 0;
  }
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (turn[f])
    {
      std::swap(faces[f][1], faces[f][2]);
    }
  }
}
} // namespace

std::vector<std::array<Index, 3>> ReconstructSurface(const Points3& points)
{
  std::vector<std::array<Index, 3>> faces;
  if (points.size() < 4)
  {
    return faces;
  }
  // numbered in the order of the positions: the triangulation's insertion (a fixed shuffle,
  // then a spatial sort) and the front (its ties, its winding) then follow the positions, not
  // the caller's numbering
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Vector3& p = points[a];
    const Vector3& q = points[b];
    return std::tie(p.x(), p.y(), p.z(), a) < std::tie(q.x(), q.y(), q.z(), b);
  });
  std::vector<std::pair<Kernel::Point_3, std::size_t>> input;
  input.reserve(points.size());
  for (std::size_t rank = 0; rank < order.size(); ++rank)
  {
    const Vector3& p = points[order[rank]];
    input.emplace_back(Kernel::Point_3(p.x(), p.y(), p.z()), rank);
  }
  Triangulation3 triangulation(input.begin(), input.end());
  if (triangulation.dimension() < 3)
  {
    return faces; // a plane: the reconstruction would add a point of its own off it
  }
  Reconstruction reconstruction(triangulation);
  reconstruction.run(); // the published defaults: radius ratio bound 5, beta 0.52
  const auto& surface = reconstruction.triangulation_data_structure_2();
  for (auto face = surface.faces_begin(); face != surface.faces_end(); ++face)
  {
    if (face->is_on_surface())
    {
      faces.push_back({ static_cast<Index>(face->vertex(0)->vertex_3()->id()),
        static_cast<Index>(face->vertex(1)->vertex_3()->id()), static_cast<Index>(face->vertex(2)->vertex_3()->id()) });
    }
  }
  // wound by the positions' order (the ranks), then in the caller's numbers
  for (auto& f : faces)
  {
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  }
  WindDeterministically(faces);
  for (auto& f : faces)
  {
    for (Index& v : f)
    {
      v = static_cast<Index>(order[static_cast<std::size_t>(v)]);
    }
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  }
  // in the order of the points: whoever walks them gets one result
  std::sort(faces.begin(), faces.end());
  return faces;
}

std::vector<std::array<Index, 3>> ReconstructSurface(const Points3& points, const ProcessGroup& group)
{
  std::vector<std::array<Index, 3>> faces;
  std::vector<std::int64_t> corners;
  if (group.Rank() == 0)
  {
    try
    {
      faces = ReconstructSurface(points);
    }
    catch (const std::exception&)
    {
      faces.clear(); // (CGAL's failures, memory): no surface, as for too few points
    }
    for (const auto& f : faces)
    {
      corners.insert(corners.end(), f.begin(), f.end());
    }
  }
  if (group.Size() == 1)
  {
    return faces;
  }
  corners = group.Gather(corners);
  faces.resize(corners.size() / 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    faces[f] = { corners[3 * f], corners[3 * f + 1], corners[3 * f + 2] };
  }
  return faces;
}

} // namespace pointdetail
