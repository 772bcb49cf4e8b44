#include "PointGrid.h"

#include "Error.h"
#include "Parallel.h"
#include "RadixSort.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace pointdetail
{

namespace
{
constexpr double PointsPerCell = 16.0;

} // namespace

std::uint64_t PointGrid::KeyOf(const Vector3& p) const
{
  std::int64_t c[3];
  for (int a = 0; a < 3; ++a)
  {
    c[a] = static_cast<std::int64_t>(std::clamp(std::floor((p[a] - this->Origin[a]) / this->Cell),
      0.0, static_cast<double>(this->Dims[a] - 1)));
  }
  return static_cast<std::uint64_t>(c[0] + this->Dims[0] * (c[1] + this->Dims[1] * c[2]));
}

void PointGrid::Sort(const Positions& position)
{
  LargeBuffer<std::uint64_t> keys(this->Count);
  LargeBuffer<std::uint32_t> order(this->Count);
  ParallelFor(0, this->Count, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      keys[i] = this->KeyOf(position(i));
      order[i] = static_cast<std::uint32_t>(i);
    }
  });
  RadixSortByKey(keys, order); // (equal keys keep ascending indices)
  this->Keys.clear();
  this->Starts.clear();
  for (std::size_t i = 0; i < this->Count; ++i)
  {
    if (i == 0 || keys[i] != keys[i - 1])
    {
      this->Keys.push_back(keys[i]);
      this->Starts.push_back(i);
    }
  }
  this->Starts.push_back(this->Count);
  this->Order = std::move(order);
}

void PointGrid::Build(std::size_t count, const Positions& position)
{
  if (count >= std::numeric_limits<std::uint32_t>::max())
  {
    throw Error("a point grid holds fewer than 2^32 points");
  }
  this->Count = count;
  Vector3 lo = Vector3::Zero(), hi = Vector3::Zero();
  for (std::size_t i = 0; i < count; ++i)
  {
    const Vector3 p = position(i);
    lo = i == 0 ? p : lo.cwiseMin(p);
    hi = i == 0 ? p : hi.cwiseMax(p);
  }
  const Vector3 extent =
    (hi - lo).cwiseMax(Vector3::Constant(1e-9 * (1.0 + lo.cwiseAbs().maxCoeff())));
  this->Origin = lo;
  // a first size from the volume, then refined for the occupancy a surface gives
  this->Cell =
    std::cbrt(extent.prod() * PointsPerCell / std::max<double>(1.0, static_cast<double>(count)));
  for (int attempt = 0; attempt < 3; ++attempt)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Dims[a] =
        std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(extent[a] / this->Cell)) + 1);
    }
    // (a grid of more than 2^62 cells: a sparser start)
    while (static_cast<double>(this->Dims[0]) * this->Dims[1] * this->Dims[2] > 4e18)
    {
      this->Cell *= 2.0;
      for (int a = 0; a < 3; ++a)
        this->Dims[a] = std::max<std::int64_t>(
          1, static_cast<std::int64_t>(std::ceil(extent[a] / this->Cell)) + 1);
    }
    this->Sort(position);
    const double occupancy =
      static_cast<double>(count) / std::max<std::size_t>(1, this->Keys.size());
    if (occupancy <= 4.0 * PointsPerCell || count < 1000)
    {
      break;
    }
    this->Cell *= std::sqrt(PointsPerCell / occupancy); // points on a surface: occupancy ~ cell^2
  }
}

std::pair<std::size_t, std::size_t> PointGrid::CellRange(
  std::int64_t x, std::int64_t y, std::int64_t z) const
{
  if (x < 0 || y < 0 || z < 0 || x >= this->Dims[0] || y >= this->Dims[1] || z >= this->Dims[2])
  {
    return { 0, 0 };
  }
  const std::uint64_t key = static_cast<std::uint64_t>(x + this->Dims[0] * (y + this->Dims[1] * z));
  const auto at = std::lower_bound(this->Keys.begin(), this->Keys.end(), key);
  if (at == this->Keys.end() || *at != key)
  {
    return { 0, 0 };
  }
  const std::size_t k = static_cast<std::size_t>(at - this->Keys.begin());
  return { this->Starts[k], this->Starts[k + 1] };
}

void PointGrid::Within(
  const Vector3& center, double radius, const Positions& position, IndexList& result) const
{
  result.clear();
  if (this->Count == 0 || !(radius >= 0.0))
  {
    return;
  }
  std::int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    // clamped as doubles: a huge radius must not overflow the cast
    const double last = static_cast<double>(this->Dims[a] - 1);
    lo[a] = static_cast<std::int64_t>(
      std::clamp(std::floor((center[a] - radius - this->Origin[a]) / this->Cell), 0.0, last));
    hi[a] = static_cast<std::int64_t>(
      std::clamp(std::floor((center[a] + radius - this->Origin[a]) / this->Cell), -1.0, last));
  }
  const double r2 = radius * radius;
  for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
  {
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
    {
      // a row of cells along x is a run of keys
      const std::uint64_t row = static_cast<std::uint64_t>(this->Dims[0] * (y + this->Dims[1] * z));
      auto at = std::lower_bound(
        this->Keys.begin(), this->Keys.end(), row + static_cast<std::uint64_t>(lo[0]));
      for (; at != this->Keys.end() && *at <= row + static_cast<std::uint64_t>(hi[0]); ++at)
      {
        const std::size_t k = static_cast<std::size_t>(at - this->Keys.begin());
        for (std::size_t j = this->Starts[k]; j < this->Starts[k + 1]; ++j)
        {
          if ((position(this->Order[j]) - center).squaredNorm() <= r2)
          {
            result.push_back(static_cast<Index>(this->Order[j]));
          }
        }
      }
    }
  }
  std::sort(result.begin(), result.end());
}

Index PointGrid::Nearest(const Vector3& q, const Positions& position) const
{
  if (this->Count == 0)
  {
    return -1;
  }
  using Candidate = std::tuple<double, double, double, double, Index>;
  const double inf = std::numeric_limits<double>::infinity();
  Candidate best{ inf, inf, inf, inf, -1 };
  const auto consider = [&](std::size_t k) {
    const Vector3 p = position(this->Order[k]);
    best = std::min(best,
      Candidate{ (p - q).squaredNorm(), p.x(), p.y(), p.z(), static_cast<Index>(this->Order[k]) });
  };
  std::int64_t c[3];
  for (int a = 0; a < 3; ++a)
  {
    c[a] = static_cast<std::int64_t>(std::clamp(std::floor((q[a] - this->Origin[a]) / this->Cell),
      0.0, static_cast<double>(this->Dims[a] - 1)));
  }
  // the distance from q to its (clamped) cell's box: no point is nearer than that, nor than
  // (ring - 1) cells once the rings before one have been looked at
  Vector3 outside = Vector3::Zero();
  for (int a = 0; a < 3; ++a)
  {
    const double low = this->Origin[a] + c[a] * this->Cell, high = low + this->Cell;
    outside[a] = q[a] < low ? low - q[a] : q[a] > high ? q[a] - high : 0.0;
  }
  const double offset = outside.norm();
  const std::int64_t widest = std::max({ this->Dims[0], this->Dims[1], this->Dims[2] });
  std::size_t visited = 0;
  for (std::int64_t ring = 0; ring <= widest; ++ring)
  {
    // every point of a cell beyond this ring is farther than ring * Cell from q's cell
    const double reach = std::max(offset, static_cast<double>(ring - 1) * this->Cell);
    if (std::get<4>(best) >= 0 && ring > 0 && reach * reach > std::get<0>(best))
    {
      break;
    }
    if (visited > 4 * this->Keys.size() + 64)
    {
      // far from every point: look at all of them
      for (std::size_t k = 0; k < this->Count; ++k)
        consider(k);
      return std::get<4>(best);
    }
    for (std::int64_t z = c[2] - ring; z <= c[2] + ring; ++z)
      for (std::int64_t y = c[1] - ring; y <= c[1] + ring; ++y)
        for (std::int64_t x = c[0] - ring; x <= c[0] + ring; ++x)
        {
          if (std::max({ std::abs(x - c[0]), std::abs(y - c[1]), std::abs(z - c[2]) }) != ring)
          {
            continue; // inside: an earlier ring's
          }
          ++visited;
          const auto [begin, end] = this->CellRange(x, y, z);
          for (std::size_t k = begin; k < end; ++k)
            consider(k);
        }
  }
  return std::get<4>(best);
}

} // namespace pointdetail
