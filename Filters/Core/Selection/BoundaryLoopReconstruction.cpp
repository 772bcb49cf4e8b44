#include "BoundaryLoopReconstruction.h"

#include "BoundaryLoopRepair.h"
#include "DiskLikeness.h"
#include "Error.h"
#include "FaceBoundaryLoop.h"
#include "KdTree.h"
#include "SurfaceReconstruction.h"

#include <algorithm>

namespace pointdetail::patch
{

namespace
{

// The patch points reached from `from` along the graph, through points `admit` takes, at most
// `steps` steps (negative: no limit); `from` first, then in the order reached.
template <typename Admit>
std::vector<LocalIndex> Spread(const Graph& graph, const std::vector<char>& inPatch,
  const std::vector<LocalIndex>& from, Admit admit, int steps)
{
  std::vector<char> seen(inPatch.size(), 0);
  for (const LocalIndex v : from)
  {
    seen[static_cast<std::size_t>(v)] = 1;
  }
  std::vector<LocalIndex> reached = from;
  std::size_t levelBegin = 0;
  for (int step = 0; (steps < 0 || step < steps) && levelBegin < reached.size(); ++step)
  {
    const std::size_t levelEnd = reached.size();
    for (std::size_t k = levelBegin; k < levelEnd; ++k)
    {
      const std::size_t i = static_cast<std::size_t>(reached[k]);
      for (std::int64_t e = graph.Offsets[i]; e < graph.Offsets[i + 1]; ++e)
      {
        const LocalIndex w = graph.Targets[static_cast<std::size_t>(e)];
        if (inPatch[static_cast<std::size_t>(w)] && !seen[static_cast<std::size_t>(w)] && admit(w))
        {
          seen[static_cast<std::size_t>(w)] = 1;
          reached.push_back(w);
        }
      }
    }
    levelBegin = levelEnd;
  }
  return reached;
}

// The patch points within `steps` graph steps of the rim along the loop, ascending: the rim
// points joined to the loop through rim points (not the few inside the patch that irregular
// sampling marks), then `steps` graph steps from them.
std::vector<LocalIndex> RimBand(const Graph& graph, const Rim& rim,
  const std::vector<char>& inPatch, const std::vector<LocalIndex>& loop, int steps)
{
  const std::vector<LocalIndex> joined = Spread(
    graph, inPatch, loop, [&](LocalIndex w) { return rim.IsRim[static_cast<std::size_t>(w)] != 0; },
    -1);
  std::vector<LocalIndex> band = Spread(
    graph, inPatch, joined, [](LocalIndex) { return true; }, steps);
  std::sort(band.begin(), band.end());
  return band;
}

// Points whose neighbours all left the patch with the rim points outside the loop would be
// cut off from it: they leave too.
void KeepJoinedToLoop(
  const Graph& graph, const std::vector<LocalIndex>& loop, std::vector<char>& inPatch)
{
  std::vector<char> joined(inPatch.size(), 0);
  for (const LocalIndex v : Spread(
         graph, inPatch, loop, [](LocalIndex) { return true; }, -1))
  {
    joined[static_cast<std::size_t>(v)] = 1;
  }
  for (std::size_t i = 0; i < inPatch.size(); ++i)
  {
    inPatch[i] = inPatch[i] && joined[i];
  }
}

// A reconstructed triangle longer than LongestReconstructedEdge spacings: where the band's edges
// are concave the front closes gaps with such triangles, which would take the loop across
// unselected surface.
bool BridgesAGap(const Neighborhood& hood, const std::vector<LocalIndex>& band,
  const Points3& bandPoints, const std::array<Index, 3>& f)
{
  double spacing = 0.0, longest = 0.0;
  for (std::size_t k = 0; k < 3; ++k)
  {
    const std::size_t a = static_cast<std::size_t>(f[k]);
    const std::size_t b = static_cast<std::size_t>(f[(k + 1) % 3]);
    spacing += hood.Spacing[static_cast<std::size_t>(band[a])] / 3.0;
    longest = std::max(longest, (bandPoints[a] - bandPoints[b]).norm());
  }
  return longest > LongestReconstructedEdge * spacing;
}

// The points of a loop, to ask whether others lie next to it (within 2 of their spacings).
class LoopProximity
{
public:
  LoopProximity(const Neighborhood& hood, const std::vector<LocalIndex>& loop)
    : Hood(hood)
  {
    Points3 points;
    for (const LocalIndex v : loop)
    {
      points.push_back(hood.Points[static_cast<std::size_t>(v)]);
    }
    this->Tree.Build(points);
  }

  bool Near(LocalIndex v) const
  {
    const std::size_t i = static_cast<std::size_t>(v);
    const double reach = 2.0 * this->Hood.Spacing[i];
    return this->Tree.Nearest(this->Hood.Points[i]).SquaredDistance <= reach * reach;
  }

private:
  const Neighborhood& Hood;
  KdTree3 Tree;
};

} // namespace

bool ReconstructBoundaryLoop(const Neighborhood& hood, const Graph& graph, const Rim& rim,
  const Points3& normals, const std::vector<LocalIndex>& keep, LoopResult& boundary,
  const ProcessGroup& group)
{
  const std::vector<LocalIndex> band =
    RimBand(graph, rim, boundary.InPatch, boundary.Loop, ReconstructedBandSteps);
  Points3 bandPoints, bandNormals;
  std::vector<char> onRim;
  for (const LocalIndex v : band)
  {
    bandPoints.push_back(hood.Points[static_cast<std::size_t>(v)]);
    bandNormals.push_back(normals[static_cast<std::size_t>(v)]);
    onRim.push_back(rim.IsRim[static_cast<std::size_t>(v)]);
  }
  std::vector<std::array<Index, 3>> faces = ReconstructSurface(bandPoints, group);
  faces.erase(
    std::remove_if(faces.begin(), faces.end(),
      [&](const std::array<Index, 3>& f) { return BridgesAGap(hood, band, bandPoints, f); }),
    faces.end());
  if (faces.empty())
  {
    return false;
  }
  const FaceBoundary outer = FaceBoundaryLoop(bandPoints, bandNormals, std::move(faces), onRim, -1);
  if (outer.Closed || outer.Loop.size() < SmallestLoop)
  {
    return false;
  }
  // the band's inner edge, or a hole's, has (nearly) no rim point: that is no patch boundary;
  // nor is a loop that runs out along the rim and back along the inner edge, where a gap cut
  // the band (the loops of the scans' patches are all rim)
  std::vector<LocalIndex> loop;
  std::size_t rimCount = 0;
  for (const Index b : outer.Loop)
  {
    loop.push_back(band[static_cast<std::size_t>(b)]);
    rimCount += onRim[static_cast<std::size_t>(b)] ? 1 : 0;
  }
  if (static_cast<double>(rimCount) < LoopOnRim * static_cast<double>(loop.size()))
  {
    return false;
  }
  const LoopProximity nearLoop(hood, loop);
  // rim points next to the loop in none of its faces lie outside it: they leave the patch, as
  // the polar loop drops what lies outside it (those farther in are a gap of the
  // reconstruction, inside)
  std::vector<char> covered(band.size(), 0);
  for (const auto& f : outer.Faces)
  {
    for (const Index v : f)
    {
      covered[static_cast<std::size_t>(v)] = 1;
    }
  }
  std::vector<char> inPatch = boundary.InPatch;
  for (std::size_t b = 0; b < band.size(); ++b)
  {
    if (!covered[b] && onRim[b] && nearLoop.Near(band[b]))
    {
      inPatch[static_cast<std::size_t>(band[b])] = 0;
    }
  }
  RepairBoundaryLoop(hood, normals, loop, inPatch, false);
  KeepJoinedToLoop(graph, loop, inPatch);
  if (std::any_of(keep.begin(), keep.end(),
        [&](LocalIndex v) { return !inPatch[static_cast<std::size_t>(v)]; }))
  {
    return false;
  }
  try
  {
    CheckBoundaryStaysOnSurface(hood, loop);
    CheckNoInteriorBoundary(hood, graph, inPatch, rim.IsRim, loop);
  }
  catch (const Error&)
  {
    return false; // the polar loop decides, and says why if it fails too
  }
  boundary.Loop = std::move(loop);
  boundary.InPatch = std::move(inPatch);
  return true;
}

} // namespace pointdetail::patch
