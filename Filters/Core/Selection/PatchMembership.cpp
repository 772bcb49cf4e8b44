#include "PatchMembership.h"

#include "DiskLikeness.h"
#include "Error.h"
#include "ErrorMessage.h"
#include "PatchSelectionInput.h"

namespace pointdetail::patch
{

GeodesicDisk SelectGeodesicDisk(const Neighborhood& hood, const Graph& graph,
  const Vector3& seedPoint, Index seedId, double radius)
{
  const std::size_t active = hood.ActiveCount;
  GeodesicDisk disk;
  // by position: the seed may have been merged into a coincident point
  for (std::size_t i = 0; i < active && disk.Seed < 0; ++i)
  {
    if (hood.Points[i] == seedPoint)
    {
      disk.Seed = static_cast<LocalIndex>(i);
    }
  }
  const LocalIndex seed = disk.Seed;
  disk.FromSeed = ComputeShortestPaths(graph, hood, { seed }, radius, {});
  disk.InPatch.assign(active, 0);
  for (const LocalIndex v : disk.FromSeed.Order)
  {
    disk.InPatch[static_cast<std::size_t>(v)] = 1;
  }
  const std::size_t reached = disk.FromSeed.Order.size();
  if (reached >= MinimumPatchPoints)
  {
    return disk;
  }
  std::size_t inputCount = 0; // merged coincident points count one by one here
  for (const LocalIndex v : disk.FromSeed.Order)
  {
    inputCount += hood.Members.empty()
      ? 1
      : static_cast<std::size_t>(hood.MemberOffsets[static_cast<std::size_t>(v) + 1] -
          hood.MemberOffsets[static_cast<std::size_t>(v)]);
  }
  if (inputCount >= MinimumPatchPoints)
  {
    CheckSpansAPlane(hood, disk.InPatch, inputCount); // too few distinct positions: say why
  }
  const LocalIndex nearest = hood.Neighbor(static_cast<std::size_t>(seed), 0);
  const double gap = nearest >= 0
    ? (hood.Points[static_cast<std::size_t>(nearest)] - hood.Points[static_cast<std::size_t>(seed)])
        .norm()
    : Infinity;
  throw Error(Message("only ", reached, " point(s) lie within the geodesic radius ", radius,
    " of the seed (point ", seedId, ", whose nearest neighbour is at distance ", gap,
    "); a patch needs at least ", MinimumPatchPoints, ": increase the radius"));
}

std::vector<char> SelectMarkedPatch(const Neighborhood& hood, const Graph& graph, int k)
{
  const std::size_t active = hood.ActiveCount;
  const ShortestPaths reach = ComputeShortestPaths(graph, hood, { 0 }, Infinity, {});
  if (reach.Order.size() != active)
  {
    throw Error(Message("the marked points are not one connected piece in the ", k,
      "-nearest-neighbour graph (", reach.Order.size(), " of ", active,
      " are connected to the first): mark one connected region"));
  }
  return std::vector<char>(active, 1);
}

} // namespace pointdetail::patch
