#include "SurfaceReconstruction.h"

#include "AdvancingFront.h"
#include "DelaunayFacets.h"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <numeric>
#include <tuple>

namespace pointdetail
{

std::vector<std::array<Index, 3>> ReconstructSurface(const Points3& points)
{
  if (points.size() < 4)
  {
    return {};
  }
  // numbered in the order of the positions, so that the front's ties and winding follow the
  // positions, not the caller's numbering
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Vector3& p = points[a];
    const Vector3& q = points[b];
    return std::tie(p.x(), p.y(), p.z(), a) < std::tie(q.x(), q.y(), q.z(), b);
  });
  Points3 ranked;
  ranked.reserve(points.size());
  for (const std::size_t i : order)
  {
    ranked.push_back(points[i]);
  }
  const DelaunayFacets delaunay(ranked);
  std::vector<std::array<Index, 3>> faces = GrowAdvancingFront(ranked, delaunay);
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

std::vector<std::array<Index, 3>> ReconstructSurface(
  const Points3& points, const ProcessGroup& group)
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
