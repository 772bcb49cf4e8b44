#include "PointSimplification.h"

#include "KdTree.h"
#include "PositionOrder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace pointdetail
{

namespace
{

struct Grid
{
  Vector3 Origin;
  double Cell;

  std::uint64_t Key(const Vector3& p) const
  {
    // 21 bits per axis: enough for 2 million cells along each axis
    const Vector3 c = (p - this->Origin) / this->Cell;
    auto axis = [](double x) { return static_cast<std::uint64_t>(std::clamp(x, 0.0, 2097151.0)); };
    return (axis(c.x()) << 42) | (axis(c.y()) << 21) | axis(c.z());
  }
};

// this process's points sorted by cell, then by position (and key among coincident points):
// the order of the points within a cell, which breaks the ties below, is the geometry's;
// returns the cells they occupy, in order
std::vector<std::int64_t> SortByCell(const Points3& points, const std::vector<std::int64_t>& keys,
  const Grid& grid, std::vector<std::pair<std::uint64_t, Index>>& keyed)
{
  keyed.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    keyed[i] = { grid.Key(points[i]), static_cast<Index>(i) };
  }
  std::sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first)
    {
      return a.first < b.first;
    }
    const Vector3& p = points[a.second];
    const Vector3& q = points[b.second];
    return p != q ? LexicographicallyBefore(p, q) : keys[a.second] < keys[b.second];
  });
  std::vector<std::int64_t> cells;
  for (std::size_t i = 0; i < keyed.size(); ++i)
  {
    if (i == 0 || keyed[i].first != keyed[i - 1].first)
    {
      cells.push_back(static_cast<std::int64_t>(keyed[i].first));
    }
  }
  return cells;
}

std::size_t DistinctCells(const std::vector<std::int64_t>& local, const ProcessGroup& group)
{
  if (group.Size() == 1)
  {
    return local.size();
  }
  std::vector<std::int64_t> all = group.Gather(local);
  std::sort(all.begin(), all.end());
  return static_cast<std::size_t>(std::unique(all.begin(), all.end()) - all.begin());
}

// a well mixed 64-bit number of a point's position: the points sampled are those of the
// smallest, however the points are numbered and whichever process holds them
std::uint64_t Mix(const Vector3& p)
{
  std::uint64_t z = 0x9e3779b97f4a7c15ULL;
  for (int c = 0; c < 3; ++c)
  {
    std::uint64_t bits = 0;
    const double x = p[c] == 0.0 ? 0.0 : p[c]; // (-0 and 0 alike)
    std::memcpy(&bits, &x, sizeof bits);
    z = (z ^ bits) + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
  }
  return z;
}

// mean distance to the nearest neighbour, from a sample of 256 points
double MeanSpacing(const Points3& points, const ProcessGroup& group)
{
  constexpr std::size_t samples = 256;
  // this process's candidates: (mixed position, x, y, z) of its 256 smallest mixed positions
  std::vector<std::pair<std::uint64_t, Index>> mixed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    mixed[i] = { Mix(points[i]), static_cast<Index>(i) };
  }
  const std::size_t mine = std::min(samples, mixed.size());
  std::partial_sort(mixed.begin(), mixed.begin() + static_cast<std::ptrdiff_t>(mine), mixed.end());
  std::vector<std::int64_t> candidateKeys;
  std::vector<double> candidatePoints;
  for (std::size_t c = 0; c < mine; ++c)
  {
    candidateKeys.push_back(static_cast<std::int64_t>(mixed[c].first >> 1)); // fits a signed key
    const Vector3& p = points[mixed[c].second];
    candidatePoints.insert(candidatePoints.end(), { p.x(), p.y(), p.z() });
  }
  const std::vector<std::int64_t> allKeys = group.Gather(candidateKeys);
  const std::vector<double> allPoints = group.Gather(candidatePoints);
  std::vector<std::size_t> order(allKeys.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return allKeys[a] < allKeys[b]; });
  order.resize(std::min(samples, order.size()));

  // the two nearest squared distances to each sample among this process's points, then over all
  std::vector<double> nearest(2 * order.size(), std::numeric_limits<double>::infinity());
  if (!points.empty())
  {
    const KdTree3 tree(points);
    std::vector<KdTree3::Neighbor> found;
    for (std::size_t s = 0; s < order.size(); ++s)
    {
      const Vector3 p(
        allPoints[3 * order[s]], allPoints[3 * order[s] + 1], allPoints[3 * order[s] + 2]);
      tree.KNearest(p, 2, found);
      for (std::size_t k = 0; k < found.size() && k < 2; ++k)
      {
        nearest[2 * s + k] = found[k].SquaredDistance;
      }
    }
  }
  const std::vector<double> everyone = group.Gather(nearest);
  double sum = 0.0;
  int count = 0;
  for (std::size_t s = 0; s < order.size(); ++s)
  {
    double first = std::numeric_limits<double>::infinity(), second = first;
    for (std::size_t r = 0; r < everyone.size() / nearest.size(); ++r)
    {
      for (int k = 0; k < 2; ++k)
      {
        const double d = everyone[r * nearest.size() + 2 * s + static_cast<std::size_t>(k)];
        if (d < first)
        {
          second = first;
          first = d;
        }
        else if (d < second)
        {
          second = d;
        }
      }
    }
    // the first is the sample itself
    if (std::isfinite(second) && second > 0.0)
    {
      sum += std::sqrt(second);
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

// Each cell's centroid (`keyed`: this process's points sorted by cell, `cells` their distinct
// cells in that order): this process's sums, then everyone's (a cell can span processes).
std::unordered_map<std::int64_t, Vector3> CellCentroids(const Points3& points,
  const std::vector<std::pair<std::uint64_t, Index>>& keyed, const std::vector<std::int64_t>& cells,
  const ProcessGroup& group)
{
  std::vector<double> sums; // x, y, z, count per local cell
  for (std::size_t begin = 0; begin < keyed.size();)
  {
    std::size_t end = begin;
    Vector3 sum = Vector3::Zero();
    while (end < keyed.size() && keyed[end].first == keyed[begin].first)
    {
      sum += points[keyed[end].second];
      ++end;
    }
    sums.insert(sums.end(), { sum.x(), sum.y(), sum.z(), static_cast<double>(end - begin) });
    begin = end;
  }
  std::unordered_map<std::int64_t, Vector3> centroid;
  if (group.Size() == 1)
  {
    for (std::size_t c = 0; c < cells.size(); ++c)
    {
      centroid[cells[c]] = Vector3(sums[4 * c], sums[4 * c + 1], sums[4 * c + 2]) / sums[4 * c + 3];
    }
  }
  else
  {
    const std::vector<std::int64_t> allCells = group.Gather(cells);
    const std::vector<double> allSums = group.Gather(sums);
    std::map<std::int64_t, Eigen::Vector4d> total;
    for (std::size_t c = 0; c < allCells.size(); ++c)
    {
      auto [at, fresh] = total.try_emplace(allCells[c], Eigen::Vector4d::Zero());
      at->second +=
        Eigen::Vector4d(allSums[4 * c], allSums[4 * c + 1], allSums[4 * c + 2], allSums[4 * c + 3]);
    }
    for (std::size_t c = 0; c < cells.size(); ++c)
    {
      const Eigen::Vector4d& t = total[cells[c]];
      centroid[cells[c]] = t.head<3>() / t[3];
    }
  }

  return centroid;
}

// This process's points that their cells keep: the point nearest the cell's centroid (the
// lowest by position among equals, then the smallest key), this process's best, then the best
// of all.
IndexList NearestToCentroids(const Points3& points, const std::vector<std::int64_t>& keys,
  const std::vector<std::pair<std::uint64_t, Index>>& keyed, const std::vector<std::int64_t>& cells,
  const std::unordered_map<std::int64_t, Vector3>& centroid, const ProcessGroup& group)
{
  std::vector<double> bestDistance;
  std::vector<std::int64_t> bestKey;
  std::vector<Index> bestIndex;
  for (std::size_t begin = 0, c = 0; begin < keyed.size(); ++c)
  {
    const Vector3& middle = centroid.at(cells[c]);
    std::size_t end = begin;
    Index best = keyed[begin].second;
    double nearest = (points[best] - middle).squaredNorm();
    while (end < keyed.size() && keyed[end].first == keyed[begin].first)
    {
      const double d = (points[keyed[end].second] - middle).squaredNorm();
      if (d < nearest)
      {
        nearest = d;
        best = keyed[end].second;
      }
      ++end;
    }
    bestDistance.push_back(nearest);
    bestKey.push_back(keys[best]);
    bestIndex.push_back(best);
    begin = end;
  }
  IndexList chosen;
  if (group.Size() == 1)
  {
    chosen.insert(chosen.end(), bestIndex.begin(), bestIndex.end());
  }
  else
  {
    const std::vector<std::int64_t> allCells = group.Gather(cells);
    const std::vector<double> allDistances = group.Gather(bestDistance);
    const std::vector<std::int64_t> allKeys = group.Gather(bestKey);
    std::vector<double> bestPoint;
    for (const Index b : bestIndex)
    {
      bestPoint.insert(bestPoint.end(), { points[b].x(), points[b].y(), points[b].z() });
    }
    const std::vector<double> allPoints = group.Gather(bestPoint);
    using Candidate =
      std::tuple<double, double, double, double, std::int64_t>; // distance, x, y, z, key
    std::unordered_map<std::int64_t, Candidate> winner;
    for (std::size_t c = 0; c < allCells.size(); ++c)
    {
      const Candidate candidate{ allDistances[c], allPoints[3 * c], allPoints[3 * c + 1],
        allPoints[3 * c + 2], allKeys[c] };
      auto [at, fresh] = winner.try_emplace(allCells[c], candidate);
      if (!fresh && candidate < at->second)
      {
        at->second = candidate;
      }
    }
    for (std::size_t c = 0; c < cells.size(); ++c)
    {
      if (std::get<4>(winner[cells[c]]) == bestKey[c])
      {
        chosen.push_back(bestIndex[c]);
      }
    }
  }
  return chosen;
}

} // namespace

IndexList SimplifyPoints(
  const Points3& points, Index targetCount, const IndexList& keep, double* cellSize)
{
  std::vector<std::int64_t> keys(points.size());
  std::iota(keys.begin(), keys.end(), 0);
  return SimplifyPoints(points, keys, targetCount, keep, ProcessGroup::Single(), cellSize);
}

IndexList SimplifyPoints(const Points3& points, const std::vector<std::int64_t>& keys,
  Index targetCount, const IndexList& keep, const ProcessGroup& group, double* cellSize)
{
  const Index local = static_cast<Index>(points.size());
  const Index n = static_cast<Index>(group.Sum(static_cast<double>(local)));
  if (targetCount >= n || n == 0)
  {
    IndexList all(static_cast<std::size_t>(local));
    std::iota(all.begin(), all.end(), 0);
    return all;
  }
  const double huge = std::numeric_limits<double>::max();
  std::vector<double> box{ huge, huge, huge, huge, huge, huge }; // lo, then -hi
  for (const auto& p : points)
  {
    for (int c = 0; c < 3; ++c)
    {
      box[c] = std::min(box[c], p[c]);
      box[3 + c] = std::min(box[3 + c], -p[c]);
    }
  }
  group.Minimum(box);
  const Vector3 lo(box[0], box[1], box[2]);
  const Vector3 hi(-box[3], -box[4], -box[5]);
  const double spacing = MeanSpacing(points, group);
  const double extent = (hi - lo).maxCoeff();
  // points per cell ~ (h / spacing)^2 on a surface; one counting pass corrects the estimate
  const Index kept = static_cast<Index>(group.Sum(static_cast<double>(keep.size())));
  const Index interiorTarget = std::max<Index>(1, targetCount - kept);
  double cell =
    spacing > 0.0 ? spacing * std::sqrt(static_cast<double>(n) / interiorTarget) : extent;
  cell = std::max(cell, extent / 2.0e6);
  std::vector<std::pair<std::uint64_t, Index>> keyed;
  std::vector<std::int64_t> cells;
  Grid grid{ lo, cell };
  for (int pass = 0; pass < 3; ++pass)
  {
    grid.Cell = cell;
    cells = SortByCell(points, keys, grid, keyed);
    const double ratio = static_cast<double>(DistinctCells(cells, group)) / interiorTarget;
    if (std::abs(ratio - 1.0) < 0.1 || pass == 2)
    {
      break;
    }
    cell = std::max(cell * std::sqrt(ratio), extent / 2.0e6);
  }
  if (cellSize)
  {
    *cellSize = grid.Cell;
  }

  const std::unordered_map<std::int64_t, Vector3> centroid =
    CellCentroids(points, keyed, cells, group);
  IndexList chosen = NearestToCentroids(points, keys, keyed, cells, centroid, group);
  chosen.insert(chosen.end(), keep.begin(), keep.end());
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  return chosen;
}

} // namespace pointdetail
