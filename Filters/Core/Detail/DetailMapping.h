// PointDetail core: puts detail (u, v, r, s, t) back onto a base surface,
//   p' = f'(u,v) + w (r f'_u + s f'_v + t n'),
// for all points, or incrementally for only the points an edit of a few control points moves.
//
// (u,v) never changes while a base surface is edited, so the mapper keeps the points bucketed
// by lattice span; moving control point (a,b) affects exactly the spans whose 4 x 4 support
// contains it.
#pragma once

#include "BSplineLattice.h"
#include "Types.h"

namespace pointdetail
{

class DetailMapping
{
public:
  /// `normalCoefficients` (from extraction) may be empty: mapped normals are then the base
  /// surface's. The mapper keeps references: the arrays must outlive it.
  DetailMapping(const Points2& uv, const Points3& detail, const Points3& normalCoefficients);
  // temporaries would dangle
  DetailMapping(const Points2& uv, const Points3& detail, Points3&& normalCoefficients) = delete;
  DetailMapping(const Points2& uv, Points3&& detail, const Points3& normalCoefficients) = delete;
  DetailMapping(Points2&& uv, const Points3& detail, const Points3& normalCoefficients) = delete;

  /// Maps every point. `normals` is filled when not null.
  void Map(const BSplineLattice& lattice, double scale, Points3& points, Points3* normals) const;

  /// Re-maps only the points carried by control points that differ between `previous` and
  /// `current` (same lattice shape required); returns how many points were updated, and lists
  /// them in `updatedPoints` when given (so a caller can copy just those on).
  std::size_t Update(const BSplineLattice& previous, const BSplineLattice& current, double scale,
    Points3& points, Points3* normals, std::vector<Index>* updatedPoints = nullptr);

  /// Re-maps the points carried by the given control points (storage indices).
  std::size_t UpdateControlPoints(const BSplineLattice& current, const std::vector<int>& changed,
    double scale, Points3& points, Points3* normals, std::vector<Index>* updatedPoints = nullptr);

private:
  void MapOne(const BSplineLattice& lattice, std::size_t i, double scale, Points3& points,
    Points3* normals) const;
  void BuildBuckets(const BSplineLattice& lattice);

  const Points2& UV;
  const Points3& Detail;
  const Points3& NormalCoefficients;

  // points grouped by span: span (I,J) holds BucketPoints[BucketOffsets[k] .. [k+1]), k = I + J m
  int BucketSpansU = 0;
  int BucketSpansV = 0;
  std::array<double, 4> BucketBounds{ 0, 0, 0, 0 };
  std::vector<Index> BucketOffsets;
  std::vector<Index> BucketPoints;
};

} // namespace pointdetail
