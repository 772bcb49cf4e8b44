#include "PatchPlanarMap.h"

#include "Parallel.h"
#include "TangentFrame.h"

#include <utility>

namespace pointdetail::patch
{

namespace
{

Points2 ProjectOntoMeanPlane(const Neighborhood& hood, const std::vector<char>& inPatch,
  const Points3& patchNormals, LocalIndex center)
{
  const std::size_t active = hood.ActiveCount;
  Points2 tangent(active, Vector2::Zero());
  Vector3 meanNormal = Vector3::Zero();
  for (std::size_t i = 0; i < active; ++i)
  {
    if (inPatch[i])
    {
      meanNormal += patchNormals[i];
    }
  }
  if (!(meanNormal.norm() > 0))
  {
    meanNormal = patchNormals[static_cast<std::size_t>(center)];
  }
  meanNormal.normalize();
  const Vector3 e1 = AnyPerpendicular(meanNormal);
  const Vector3 e2 = meanNormal.cross(e1);
  const Vector3 origin = hood.Points[static_cast<std::size_t>(center)];
  ParallelFor(0, active, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      const Vector3 d = hood.Points[i] - origin;
      tangent[i] = Vector2(d.dot(e1), d.dot(e2));
    }
  });
  return tangent;
}

// Each step down the tree is measured in the parent's tangent plane, and the parent's frame
// turned onto the child's normal.
Points2 DiscreteExponentialMap(const Neighborhood& hood, const Points3& patchNormals,
  const ShortestPaths& polar, LocalIndex center)
{
  const std::size_t active = hood.ActiveCount;
  Points2 tangent(active, Vector2::Zero());
  std::vector<Vector3> axis(active, Vector3::Zero());
  axis[static_cast<std::size_t>(center)] =
    AnyPerpendicular(patchNormals[static_cast<std::size_t>(center)]);
  for (const LocalIndex v : polar.Order)
  {
    const std::size_t vi = static_cast<std::size_t>(v);
    const LocalIndex up = polar.Parent[vi];
    if (up < 0)
    {
      continue;
    }
    const std::size_t ui = static_cast<std::size_t>(up);
    const Vector3& nu = patchNormals[ui];
    const Vector3 e1 = axis[ui];
    const Vector3 e2 = nu.cross(e1);
    const Vector3 step = hood.Points[vi] - hood.Points[ui];
    Vector3 flat = step - step.dot(nu) * nu;
    const double flatLength = flat.norm();
    if (flatLength > 0)
    {
      flat *= step.norm() / flatLength; // keep the step's length, as geodesic polar coordinates do
    }
    tangent[vi] = tangent[ui] + Vector2(flat.dot(e1), flat.dot(e2));
    axis[vi] = TurnOnto(e1, nu, patchNormals[vi]);
  }
  return tangent;
}

} // namespace

Points2 MapAroundCenter(const Neighborhood& hood, const std::vector<char>& inPatch,
  const Points3& patchNormals, const ShortestPaths& polar, LocalIndex center, PolarMap map)
{
  if (map == PolarMap::Projection)
  {
    return ProjectOntoMeanPlane(hood, inPatch, patchNormals, center);
  }
  return DiscreteExponentialMap(hood, patchNormals, polar, center);
}

std::array<PolarMap, 2> MapsByFit(const std::vector<char>& inPatch, const Points3& patchNormals)
{
  std::array<PolarMap, 2> maps{ PolarMap::ExponentialMap, PolarMap::Projection };
  Vector3 meanNormal = Vector3::Zero();
  std::size_t patchCount = 0;
  for (std::size_t i = 0; i < inPatch.size(); ++i)
  {
    if (inPatch[i])
    {
      meanNormal += patchNormals[i];
      ++patchCount;
    }
  }
  if (!(meanNormal.norm() > 0))
  {
    return maps;
  }
  meanNormal.normalize();
  std::size_t steep = 0;
  for (std::size_t i = 0; i < inPatch.size(); ++i)
  {
    steep += inPatch[i] && patchNormals[i].dot(meanNormal) < 0.26; // cos(75 degrees)
  }
  if (static_cast<double>(steep) <= 0.01 * static_cast<double>(patchCount))
  {
    std::swap(maps[0], maps[1]);
  }
  return maps;
}

} // namespace pointdetail::patch
