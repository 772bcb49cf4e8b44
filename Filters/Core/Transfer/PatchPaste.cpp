#include "PatchPaste.h"

#include "DetailExtraction.h"
#include "Error.h"
#include "KdTree.h"
#include "Parallel.h"
#include "ParameterDomainInterpolator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pointdetail
{

namespace
{
// median distance from each point to its nearest other point (a scan's duplicated vertices,
// at one place, do not count as neighbours)
double MedianSpacing(const Points2& points, const KdTree<2>& tree)
{
  std::vector<double> nearest(points.size());
  ParallelFor(0, points.size(), [&](std::size_t begin, std::size_t end) {
    std::vector<KdTree<2>::Neighbor> found;
    for (std::size_t i = begin; i < end; ++i)
    {
      tree.KNearest(points[i], 16, found);
      nearest[i] = 0.0;
      for (const auto& f : found)
      {
        if (f.SquaredDistance > 0.0)
        {
          nearest[i] = std::sqrt(f.SquaredDistance);
          break;
        }
      }
    }
  });
  nearest.erase(std::remove(nearest.begin(), nearest.end(), 0.0), nearest.end());
  if (nearest.empty())
  {
    return 0.0;
  }
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  return nearest[nearest.size() / 2];
}

// whether the projections around q surround it (no angular gap wider than `gap`)
bool Surrounded(const Vector2& q, const Points2& projections, const KdTree<2>& tree, double radius,
  double gap, std::vector<KdTree<2>::Neighbor>& found, std::vector<double>& angles)
{
  tree.Radius(q, radius, found);
  if (found.size() < 3)
  {
    return false;
  }
  angles.clear();
  for (const auto& f : found)
  {
    const Vector2 d = projections[static_cast<std::size_t>(f.Index)] - q;
    if (d.squaredNorm() > 0.0)
    {
      angles.push_back(std::atan2(d.y(), d.x()));
    }
    else
    {
      return true; // on a patch point
    }
  }
  std::sort(angles.begin(), angles.end());
  double widest = angles.front() + 2.0 * M_PI - angles.back();
  for (std::size_t k = 1; k < angles.size(); ++k)
  {
    widest = std::max(widest, angles[k] - angles[k - 1]);
  }
  return widest < gap;
}

// Marks the candidates covered by the patch as seen in `plane`; returns how many. Host points
// of another part of the surface that projects into the footprint (the far side of a thin
// part, a fold curling under the patch) pass the projection test too; they are told apart by
// their base surface normal, which turns away from the plane's.
std::size_t Cover(const ReferencePlane& plane, const BSplineLattice& lattice, const Points3& host,
  const Points2& hostUV, const IndexList& candidates, const Points3& patch,
  const Vector3& patchCenter, const PatchPasteOptions& options, PatchPasteResult& result)
{
  Points2 projections(patch.size());
  for (std::size_t i = 0; i < patch.size(); ++i)
  {
    projections[i] = plane.Project(patch[i]);
  }
  const KdTree<2> tree(projections);
  result.PatchSpacing = MedianSpacing(projections, tree);
  if (!(result.PatchSpacing > 0.0))
  {
    throw Error("the patch's points coincide in its reference plane: it has no extent to paste");
  }
  const double radius = options.CoverageRadius * result.PatchSpacing;
  std::vector<double> facing(
    candidates.size(), 0.0); // base normal . plane normal, for the surrounded
  std::vector<double> away(candidates.size(), std::numeric_limits<double>::infinity());
  ParallelFor(0, candidates.size(), [&](std::size_t begin, std::size_t end) {
    std::vector<KdTree<2>::Neighbor> found;
    std::vector<double> angles;
    for (std::size_t k = begin; k < end; ++k)
    {
      const auto i = static_cast<std::size_t>(candidates[k]);
      if (Surrounded(
            plane.Project(host[i]), projections, tree, radius, options.CoverageGap, found, angles))
      {
        facing[k] = lattice.Sample(hostUV[i].x(), hostUV[i].y()).Normal().dot(plane.Normal);
        away[k] = std::abs((host[i] - patchCenter).dot(plane.Normal));
      }
    }
  });
  // The plane's normal has no sign of its own: take the side the surrounded points nearest the
  // patch face, along the normal (the sheet the patch lies on; where a thin part's two sides are
  // both surrounded, as many points face each way, and their sum alone was a toss of rounding).
  const double nearest = *std::min_element(away.begin(), away.end());
  double sum = 0.0;
  for (std::size_t k = 0; k < candidates.size(); ++k)
  {
    if (away[k] <= nearest + 2.0 * result.PatchSpacing)
      sum += facing[k];
  }
  const double side = sum < 0.0 ? -1.0 : 1.0;
  const double least = std::cos(options.CoverageAngle);
  // only candidates can be covered: the rest of the host is left as it is (not covered)
  std::size_t count = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k)
  {
    const bool covered = side * facing[k] >= least && facing[k] != 0.0;
    result.Covered[static_cast<std::size_t>(candidates[k])] = covered;
    count += covered;
  }
  return count;
}

IndexList CoveredIds(const std::vector<char>& covered)
{
  IndexList ids;
  for (std::size_t i = 0; i < covered.size(); ++i)
  {
    if (covered[i])
    {
      ids.push_back(static_cast<Index>(i));
    }
  }
  return ids;
}
} // namespace

PatchPasteResult PastePatch(const BSplineLattice& hostLattice, const Points3& host,
  const Points2& hostUV, const Points3& patch, const Points3& patchNormals,
  const PatchPasteOptions& options, const ProgressFunction& progress)
{
  if (!hostLattice.IsValid())
  {
    throw Error(
      "the host's base surface lattice is invalid (empty domain or non-finite control points)");
  }
  if (host.size() != hostUV.size())
  {
    throw Error("the host has " + std::to_string(host.size()) + " points but " +
      std::to_string(hostUV.size()) + " parameters");
  }
  if (patch.size() < 3)
  {
    throw Error("the patch to paste has " + std::to_string(patch.size()) +
      " points; it needs at least three");
  }
  if (!patchNormals.empty() && patchNormals.size() != patch.size())
  {
    throw Error("the patch has " + std::to_string(patch.size()) + " points but " +
      std::to_string(patchNormals.size()) + " normals");
  }
  // the host points around the patch: the spatial search
  Vector3 center = Vector3::Zero();
  for (const auto& p : patch)
  {
    if (!p.allFinite())
    {
      throw Error("the patch has a NaN or infinite point");
    }
    center += p;
  }
  center /= static_cast<double>(patch.size());
  double reach = 0.0;
  for (const auto& p : patch)
  {
    reach = std::max(reach, (p - center).norm());
  }
  // one pass over the host (a tree over all of it would cost more than the whole paste)
  const double search = options.SearchRadiusFactor * reach;
  std::vector<char> near(host.size(), 0);
  ParallelFor(0, host.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      near[i] = (host[i] - center).squaredNorm() <= search * search;
    }
  });
  IndexList candidates;
  for (std::size_t i = 0; i < host.size(); ++i)
  {
    if (near[i])
    {
      candidates.push_back(static_cast<Index>(i));
    }
  }
  if (candidates.size() < 3)
  {
    throw Error("the patch does not lie over the host: fewer than three host points within " +
      std::to_string(options.SearchRadiusFactor) + " times its radius of its centre");
  }

  PatchPasteResult result;
  result.Covered.assign(host.size(), 0);
  // the plane of the candidates first, then of the region the patch covers in it
  result.Plane = FitReferencePlane(host, candidates);
  for (int pass = 0; pass < 2; ++pass)
  {
    result.CoveredCount =
      Cover(result.Plane, hostLattice, host, hostUV, candidates, patch, center, options, result);
    if (result.CoveredCount < 3)
    {
      throw Error("the patch covers " + std::to_string(result.CoveredCount) +
        " host points: place it on the host surface (its projection onto the host's plane must "
        "overlap the host's points)");
    }
    if (pass == 0)
    {
      result.Plane = FitReferencePlane(host, CoveredIds(result.Covered));
    }
  }
  if (progress)
  {
    progress(0.3);
  }

  // the correspondence: the host's parameter at each patch point's projection
  const IndexList covered = CoveredIds(result.Covered);
  Points2 sites(covered.size());
  Points3 siteUV(covered.size());
  for (std::size_t k = 0; k < covered.size(); ++k)
  {
    const auto i = static_cast<std::size_t>(covered[k]);
    sites[k] = result.Plane.Project(host[i]);
    siteUV[k] = Vector3(hostUV[i].x(), hostUV[i].y(), 0.0);
  }
  const ParameterDomainInterpolator interpolator(sites);
  Points2 start(patch.size());
  ParallelFor(0, patch.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      start[i] = interpolator.Interpolate(siteUV, result.Plane.Project(patch[i])).head<2>();
    }
  });
  if (progress)
  {
    progress(0.5);
  }
  DetailExtractionOptions extraction = options.Extraction;
  extraction.ProjectToBaseSurface = true;
  result.Detail = ExtractDetail(hostLattice, start, patch, patchNormals, extraction,
    progress ? ProgressFunction([&](double f) { progress(0.5 + 0.5 * f); }) : ProgressFunction());
  return result;
}

} // namespace pointdetail
