#include "PatchNeighborhood.h"

#include "Error.h"
#include "ErrorMessage.h"
#include "Parallel.h"
#include "PatchSelectionInput.h"
#include "PositionOrder.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>

namespace pointdetail::patch
{

namespace
{

// The neighbour lists of the active points, their spacing and reach; false when a list may
// reach beyond the region (its K-th neighbour farther than the point's clearance).
template <typename Clearance>
bool FindNeighbors(Neighborhood& hood, Clearance clearance, bool wholeCloud, bool& coincident)
{
  const std::size_t active = hood.ActiveCount;
  const std::size_t kk = static_cast<std::size_t>(hood.K);
  hood.Nearest.assign(active * kk, -1);
  hood.Spacing.assign(active, 0.0);
  hood.Reach.assign(active, 0.0);
  std::vector<char> exact(active, 1);
  std::atomic<bool> zero{ false };
  ParallelFor(0, active, [&](std::size_t begin, std::size_t end) {
    std::vector<KdTree3::Neighbor> found;
    bool localZero = false;
    for (std::size_t i = begin; i < end; ++i)
    {
      hood.Tree.KNearest(hood.Points[i], kk + 1, found);
      std::size_t written = 0;
      double sum = 0.0;
      double reach = 0.0;
      for (const auto& nb : found)
      {
        // by index, not by distance: coincident points are neighbours of each other
        if (nb.Index != static_cast<Index>(i) && written < kk)
        {
          hood.Nearest[i * kk + written++] = static_cast<LocalIndex>(nb.Index);
          const double d = std::sqrt(nb.SquaredDistance);
          localZero |= d == 0.0;
          sum += d;
          reach = std::max(reach, d);
        }
      }
      hood.Spacing[i] = written > 0 ? sum / static_cast<double>(written) : 0.0;
      hood.Reach[i] = reach;
      exact[i] = wholeCloud || reach <= clearance(hood.Points[i]);
    }
    if (localZero)
    {
      zero = true;
    }
  });
  coincident = zero;
  return std::all_of(exact.begin(), exact.end(), [](char e) { return e != 0; });
}

// Keeps one local point per position: the lowest local index, so an active one when any is.
void MergeCoincident(Neighborhood& hood)
{
  const std::size_t count = hood.Points.size();
  std::vector<LocalIndex> first(count, 0);
  ParallelFor(0, count, [&](std::size_t begin, std::size_t end) {
    std::vector<KdTree3::Neighbor> found;
    for (std::size_t i = begin; i < end; ++i)
    {
      hood.Tree.Radius(hood.Points[i], 0.0, found);
      Index lowest = static_cast<Index>(i);
      for (const auto& nb : found)
      {
        lowest = std::min(lowest, nb.Index);
      }
      first[i] = static_cast<LocalIndex>(lowest);
    }
  });
  std::vector<LocalIndex> merged(count, -1);
  IndexList ids;
  Points3 kept;
  std::size_t active = 0;
  for (std::size_t i = 0; i < count; ++i)
  {
    if (first[i] == static_cast<LocalIndex>(i))
    {
      merged[i] = static_cast<LocalIndex>(ids.size());
      ids.push_back(hood.Ids[i]);
      kept.push_back(hood.Points[i]);
      active += i < hood.ActiveCount;
    }
  }
  std::vector<std::int64_t> offsets(ids.size() + 1, 0);
  for (std::size_t i = 0; i < count; ++i)
  {
    offsets[static_cast<std::size_t>(merged[static_cast<std::size_t>(first[i])]) + 1]++;
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  IndexList members(count);
  std::vector<std::int64_t> cursor(offsets.begin(), offsets.end() - 1);
  for (std::size_t i = 0; i < count; ++i) // in local order: input order within each kind
  {
    const std::size_t m = static_cast<std::size_t>(merged[static_cast<std::size_t>(first[i])]);
    members[static_cast<std::size_t>(cursor[m]++)] = hood.Ids[i];
  }
  hood.Ids = std::move(ids);
  hood.Points = std::move(kept);
  hood.ActiveCount = active;
  hood.MemberOffsets = std::move(offsets);
  hood.Members = std::move(members);
  hood.Tree.Build(hood.Points);
}

// Sorts point indices along a Z-order curve over their bounding box (21 bits an axis), then by
// x, y, z, then index: an order of the positions alone that keeps neighbours close.
void SortByPosition(const Points3& points, IndexList::iterator begin, IndexList::iterator end)
{
  if (end - begin < 2)
  {
    return;
  }
  Vector3 lo = points[static_cast<std::size_t>(*begin)], hi = lo;
  for (auto it = begin; it != end; ++it)
  {
    lo = lo.cwiseMin(points[static_cast<std::size_t>(*it)]);
    hi = hi.cwiseMax(points[static_cast<std::size_t>(*it)]);
  }
  const Vector3 scale = (hi - lo).cwiseMax(Vector3::Constant(1e-300)).cwiseInverse() * 2097151.0;
  std::vector<std::pair<std::uint64_t, Index>> keyed;
  keyed.reserve(static_cast<std::size_t>(end - begin));
  for (auto it = begin; it != end; ++it)
  {
    const Vector3 c = (points[static_cast<std::size_t>(*it)] - lo).cwiseProduct(scale);
    const std::uint64_t code = MortonKey(static_cast<std::uint64_t>(c.x()),
      static_cast<std::uint64_t>(c.y()), static_cast<std::uint64_t>(c.z()));
    keyed.emplace_back(code, *it);
  }
  std::sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : LowerByPosition(points, a.second, b.second);
  });
  for (std::size_t k = 0; k < keyed.size(); ++k)
  {
    begin[static_cast<std::ptrdiff_t>(k)] = keyed[k].second;
  }
}

// Gathers the points with inRegion(p), active ones (isActive(i), a subset) first, merges
// coincident ones and finds the neighbours of the active points among them. The lists are
// exact when every active point's K-th neighbour is within clearance(p) (its distance to the
// region's border); returns false otherwise, so that the caller grows the region.
template <typename Active, typename Inside, typename Clearance>
bool GatherNeighborhood(const Points3& points, int k, Active isActive, Inside inRegion,
  Clearance clearance, bool partOfLargerCloud, Neighborhood& result)
{
  const std::size_t n = points.size();
  std::vector<char> kind(n, 0); // 0 outside, 1 region, 2 active
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      kind[i] = isActive(i) ? 2 : (inRegion(points[i]) ? 1 : 0);
    }
  });
  result = Neighborhood();
  result.K = k;
  for (const int wanted : { 2, 1 })
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      if (kind[i] == wanted)
      {
        result.Ids.push_back(static_cast<Index>(i));
      }
    }
    if (wanted == 2)
    {
      result.ActiveCount = result.Ids.size();
    }
  }
  // each kind in an order of position, a Z-order curve over the region's box (then x, y, z, then
  // index for coincident points): every tie the selection breaks by local index is then broken
  // by where the points are, not by how they are numbered, and neighbours stay close in memory
  SortByPosition(points, result.Ids.begin(),
    result.Ids.begin() + static_cast<std::ptrdiff_t>(result.ActiveCount));
  SortByPosition(
    points, result.Ids.begin() + static_cast<std::ptrdiff_t>(result.ActiveCount), result.Ids.end());
  const bool wholeCloud = !partOfLargerCloud && result.Ids.size() == n;
  result.Points.resize(result.Ids.size());
  for (std::size_t i = 0; i < result.Ids.size(); ++i)
  {
    result.Points[i] = points[static_cast<std::size_t>(result.Ids[i])];
  }
  result.Tree.Build(result.Points);
  bool coincident = false;
  const bool exact = FindNeighbors(result, clearance, wholeCloud, coincident);
  if (!coincident)
  {
    return exact;
  }
  MergeCoincident(result);
  return FindNeighbors(result, clearance, wholeCloud, coincident);
}

// The margin after a region turned out too small: at least doubled, and wide enough for the
// longest neighbour list seen.
double GrownMargin(double margin, const Neighborhood& hood)
{
  return std::max(2.0 * margin, 1.5 * *std::max_element(hood.Reach.begin(), hood.Reach.end()));
}

} // namespace

Neighborhood GatherDiskNeighborhood(const Points3& points, int k, const Vector3& seed,
  double radius, bool partOfLargerCloud, double* marginUsed)
{
  Neighborhood hood;
  double margin = 0.25 * radius;
  while (!GatherNeighborhood(
    points, k, [&](std::size_t i) { return (points[i] - seed).norm() <= radius; },
    [&](const Vector3& p) { return (p - seed).norm() <= radius + margin; },
    [&](const Vector3& p) { return radius + margin - (p - seed).norm(); }, partOfLargerCloud, hood))
  {
    margin = GrownMargin(margin, hood);
  }
  if (marginUsed)
  {
    *marginUsed = margin;
  }
  return hood;
}

Neighborhood GatherMarkedNeighborhood(const Points3& points, int k, const std::vector<char>& marked,
  bool partOfLargerCloud, double* marginUsed)
{
  const std::size_t n = points.size();
  Vector3 lo = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 hi = -lo;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (marked[i])
    {
      lo = lo.cwiseMin(points[i]);
      hi = hi.cwiseMax(points[i]);
      ++count;
    }
  }
  if (count == 0)
  {
    throw Error("no point is marked in the selection");
  }
  if (count < MinimumPatchPoints)
  {
    throw Error(
      Message("only ", count, " points are marked; a patch needs at least ", MinimumPatchPoints));
  }
  // the bounding box of the marked points, with room for their neighbour lists
  Neighborhood hood;
  double margin = std::max(0.05 * (hi - lo).norm(), 1e-9 * (1.0 + lo.cwiseAbs().maxCoeff()));
  while (!GatherNeighborhood(
    points, k, [&](std::size_t i) { return marked[i] != 0; },
    [&](const Vector3& p) {
      return ((p - lo).array() >= -margin).all() && ((hi - p).array() >= -margin).all();
    },
    [&](const Vector3&) { return margin; }, partOfLargerCloud, hood))
  {
    margin = GrownMargin(margin, hood);
  }
  if (marginUsed)
  {
    *marginUsed = margin;
  }
  return hood;
}

std::vector<LocalIndex> LocalOfInput(const Neighborhood& hood, std::size_t inputCount)
{
  std::vector<LocalIndex> localOf(inputCount, -1);
  for (std::size_t i = 0; i < hood.Ids.size(); ++i)
  {
    if (hood.Members.empty())
    {
      localOf[static_cast<std::size_t>(hood.Ids[i])] = static_cast<LocalIndex>(i);
      continue;
    }
    for (std::int64_t m = hood.MemberOffsets[i]; m < hood.MemberOffsets[i + 1]; ++m)
    {
      localOf[static_cast<std::size_t>(hood.Members[static_cast<std::size_t>(m)])] =
        static_cast<LocalIndex>(i);
    }
  }
  return localOf;
}

} // namespace pointdetail::patch
