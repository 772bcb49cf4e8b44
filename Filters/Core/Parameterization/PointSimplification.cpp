#include "PointSimplification.h"

#include "PositionOrder.h"
#include "RadixSort.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace pointdetail
{

namespace
{

// A uniform grid over the points' box: a cell's key is its number, x fastest, below the count
// of cells (so that sorting by it takes few passes).
struct Grid
{
  Vector3 Origin;
  double Cell;
  std::array<std::uint64_t, 3> Cells; // along each axis

  Grid(const Vector3& lo, const Vector3& hi, double cell)
    : Origin(lo)
    , Cell(cell)
  {
    for (int c = 0; c < 3; ++c)
      this->Cells[c] = this->Index(hi[c] - lo[c]) + 1;
  }

  std::uint64_t Key(const Vector3& p) const
  {
    return this->Index(p.x() - this->Origin.x()) +
      this->Cells[0] *
      (this->Index(p.y() - this->Origin.y()) +
        this->Cells[1] * this->Index(p.z() - this->Origin.z()));
  }

  /// The number of cells, or 0 when they are too many to count in a bitmap.
  std::uint64_t CountableCells() const
  {
    const double total = static_cast<double>(this->Cells[0]) * static_cast<double>(this->Cells[1]) *
      static_cast<double>(this->Cells[2]);
    return total <= static_cast<double>(std::uint64_t(1) << 28)
      ? this->Cells[0] * this->Cells[1] * this->Cells[2]
      : 0;
  }

private:
  // 21 bits per axis: enough for 2 million cells along each axis
  std::uint64_t Index(double offset) const
  {
    return static_cast<std::uint64_t>(std::clamp(offset / this->Cell, 0.0, 2097151.0));
  }
};

// This process's points sorted by cell (in their order within one: nothing below depends on it).
struct ByCell
{
  std::vector<std::uint64_t> Cell;
  IndexList Point;
};

// Sorts this process's points by cell into `sorted`; returns the cells they occupy, in order.
std::vector<std::int64_t> SortByCell(const Points3& points, const Grid& grid, ByCell& sorted)
{
  sorted.Cell.resize(points.size());
  sorted.Point.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    sorted.Cell[i] = grid.Key(points[i]);
    sorted.Point[i] = static_cast<Index>(i);
  }
  RadixSortByKey(sorted.Cell, sorted.Point);
  std::vector<std::int64_t> cells;
  for (std::size_t i = 0; i < sorted.Cell.size(); ++i)
  {
    if (i == 0 || sorted.Cell[i] != sorted.Cell[i - 1])
    {
      cells.push_back(static_cast<std::int64_t>(sorted.Cell[i]));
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

// The number of cells of `grid` the points occupy, over every process.
std::size_t OccupiedCells(const Points3& points, const Grid& grid, const ProcessGroup& group)
{
  const std::uint64_t countable = grid.CountableCells();
  if (group.Size() == 1 && countable > 0)
  {
    std::vector<bool> occupied(countable, false);
    std::size_t count = 0;
    for (const Vector3& p : points)
    {
      const std::uint64_t key = grid.Key(p);
      count += !occupied[key];
      occupied[key] = true;
    }
    return count;
  }
  std::vector<std::int64_t> cells(points.size()); // (processes, or too many cells for a bitmap)
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    cells[i] = static_cast<std::int64_t>(grid.Key(points[i]));
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return DistinctCells(cells, group);
}

// Each cell's centroid (`sorted`: this process's points by cell, `cells` their distinct
// cells in that order): this process's sums, then everyone's (a cell can span processes). The
// sums are of the points in fixed point (2^-36 of the box's extent from its low corner), exact:
// the same whatever the order of the points in a cell and whichever process holds them.
std::unordered_map<std::int64_t, Vector3> CellCentroids(const Points3& points, const ByCell& sorted,
  const std::vector<std::int64_t>& cells, const Grid& grid, double extent,
  const ProcessGroup& group)
{
  const double scale = extent > 0.0 ? std::ldexp(1.0, 36) / extent : 1.0;
  std::vector<std::int64_t> sums; // x, y, z, count per local cell
  for (std::size_t begin = 0; begin < sorted.Cell.size();)
  {
    std::size_t end = begin;
    std::int64_t sum[3] = { 0, 0, 0 };
    while (end < sorted.Cell.size() && sorted.Cell[end] == sorted.Cell[begin])
    {
      const Vector3 offset = points[sorted.Point[end]] - grid.Origin;
      for (int c = 0; c < 3; ++c)
        sum[c] += std::llround(offset[c] * scale);
      ++end;
    }
    sums.insert(sums.end(), { sum[0], sum[1], sum[2], static_cast<std::int64_t>(end - begin) });
    begin = end;
  }
  std::unordered_map<std::int64_t, std::array<std::int64_t, 4>> total;
  const std::vector<std::int64_t> allCells = group.Size() == 1 ? cells : group.Gather(cells);
  const std::vector<std::int64_t> allSums = group.Size() == 1 ? sums : group.Gather(sums);
  for (std::size_t c = 0; c < allCells.size(); ++c)
  {
    auto [at, fresh] = total.try_emplace(allCells[c], std::array<std::int64_t, 4>{});
    for (std::size_t k = 0; k < 4; ++k)
      at->second[k] += allSums[4 * c + k];
  }
  std::unordered_map<std::int64_t, Vector3> centroid;
  for (const std::int64_t cell : cells)
  {
    const auto& t = total.at(cell);
    const double count = static_cast<double>(t[3]);
    centroid[cell] = grid.Origin +
      Vector3(static_cast<double>(t[0]), static_cast<double>(t[1]), static_cast<double>(t[2])) /
        (count * scale);
  }
  return centroid;
}

// This process's points that their cells keep: the point nearest the cell's centroid (the
// lowest by position among equals, then the smallest key), this process's best, then the best
// of all.
IndexList NearestToCentroids(const Points3& points, const std::vector<std::int64_t>& keys,
  const ByCell& sorted, const std::vector<std::int64_t>& cells,
  const std::unordered_map<std::int64_t, Vector3>& centroid, const ProcessGroup& group)
{
  std::vector<double> bestDistance;
  std::vector<std::int64_t> bestKey;
  std::vector<Index> bestIndex;
  for (std::size_t begin = 0, c = 0; begin < sorted.Cell.size(); ++c)
  {
    const Vector3& middle = centroid.at(cells[c]);
    std::size_t end = begin;
    Index best = sorted.Point[begin];
    double nearest = (points[best] - middle).squaredNorm();
    while (end < sorted.Cell.size() && sorted.Cell[end] == sorted.Cell[begin])
    {
      const Index i = sorted.Point[end];
      const double d = (points[i] - middle).squaredNorm();
      const bool before = points[i] != points[best]
        ? LexicographicallyBefore(points[i], points[best])
        : keys[i] < keys[best];
      if (d < nearest || (d == nearest && before))
      {
        nearest = d;
        best = i;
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
  // a cell from the box's two longest sides, as for a flat patch filling them, then made
  // larger or smaller until the cells the points occupy are the target's count to 10% (points
  // on a surface: the count goes as the inverse square of the cell; coming from larger cells,
  // the estimate is never the saturated count of cells finer than the spacing)
  std::array<double, 3> sides{ hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z() };
  std::sort(sides.begin(), sides.end());
  const double extent = sides[2];
  const Index kept = static_cast<Index>(group.Sum(static_cast<double>(keep.size())));
  const Index interiorTarget = std::max<Index>(1, targetCount - kept);
  const double smallest = extent > 0.0 ? extent / 2.0e6 : 1.0; // (21 bits a cell's axis)
  double cell =
    std::max(std::sqrt(std::max(sides[2] * sides[1], sides[2] * sides[2] * 1e-6) / interiorTarget),
      smallest);
  Grid grid(lo, hi, cell);
  for (int pass = 0; pass < 8; ++pass)
  {
    grid = Grid(lo, hi, cell);
    const double ratio = static_cast<double>(OccupiedCells(points, grid, group)) / interiorTarget;
    if (std::abs(ratio - 1.0) < 0.1 || pass == 7)
    {
      break;
    }
    cell = std::max(cell * std::sqrt(ratio), smallest);
  }
  ByCell sorted;
  const std::vector<std::int64_t> cells = SortByCell(points, grid, sorted);
  if (cellSize)
  {
    *cellSize = grid.Cell;
  }

  const std::unordered_map<std::int64_t, Vector3> centroid =
    CellCentroids(points, sorted, cells, grid, extent, group);
  IndexList chosen = NearestToCentroids(points, keys, sorted, cells, centroid, group);
  chosen.insert(chosen.end(), keep.begin(), keep.end());
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  return chosen;
}

} // namespace pointdetail
