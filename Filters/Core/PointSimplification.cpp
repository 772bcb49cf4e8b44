#include "PointSimplification.h"

#include "KdTree.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>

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

// points sorted by cell; returns the number of occupied cells
std::size_t SortByCell(const Points3& points, const Grid& grid, std::vector<std::pair<std::uint64_t, Index>>& keyed)
{
  keyed.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    keyed[i] = { grid.Key(points[i]), static_cast<Index>(i) };
  }
  std::sort(keyed.begin(), keyed.end());
  std::size_t cells = 0;
  for (std::size_t i = 0; i < keyed.size(); ++i)
  {
    cells += (i == 0 || keyed[i].first != keyed[i - 1].first);
  }
  return cells;
}

// mean distance to the nearest neighbour, from a sample of points
double MeanSpacing(const Points3& points)
{
  const KdTree3 tree(points);
  std::mt19937 random(1);
  std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
  std::vector<KdTree3::Neighbor> found;
  double sum = 0.0;
  int count = 0;
  for (int s = 0; s < 256; ++s)
  {
    tree.KNearest(points[pick(random)], 2, found);
    if (found.size() == 2 && found[1].SquaredDistance > 0.0)
    {
      sum += std::sqrt(found[1].SquaredDistance);
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

} // namespace

IndexList SimplifyPoints(const Points3& points, Index targetCount, const IndexList& keep, double* cellSize)
{
  const Index n = static_cast<Index>(points.size());
  if (targetCount >= n || n == 0)
  {
    IndexList all(static_cast<std::size_t>(n));
    std::iota(all.begin(), all.end(), 0);
    return all;
  }
  Vector3 lo = points[0], hi = points[0];
  for (const auto& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double spacing = MeanSpacing(points);
  const double extent = (hi - lo).maxCoeff();
  // points per cell ~ (h / spacing)^2 on a surface; one counting pass corrects the estimate
  const Index interiorTarget = std::max<Index>(1, targetCount - static_cast<Index>(keep.size()));
  double cell = spacing > 0.0 ? spacing * std::sqrt(static_cast<double>(n) / interiorTarget) : extent;
  cell = std::max(cell, extent / 2.0e6);
  std::vector<std::pair<std::uint64_t, Index>> keyed;
  Grid grid{ lo, cell };
  for (int pass = 0; pass < 3; ++pass)
  {
    grid.Cell = cell;
    const std::size_t cells = SortByCell(points, grid, keyed);
    const double ratio = static_cast<double>(cells) / interiorTarget;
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
  IndexList chosen(keep.begin(), keep.end());
  for (std::size_t begin = 0; begin < keyed.size();)
  {
    std::size_t end = begin;
    Vector3 centroid = Vector3::Zero();
    while (end < keyed.size() && keyed[end].first == keyed[begin].first)
    {
      centroid += points[keyed[end].second];
      ++end;
    }
    centroid /= static_cast<double>(end - begin);
    Index best = keyed[begin].second;
    double bestDistance = (points[best] - centroid).squaredNorm();
    for (std::size_t k = begin + 1; k < end; ++k)
    {
      const double d = (points[keyed[k].second] - centroid).squaredNorm();
      if (d < bestDistance)
      {
        bestDistance = d;
        best = keyed[k].second;
      }
    }
    chosen.push_back(best);
    begin = end;
  }
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  return chosen;
}

} // namespace pointdetail
