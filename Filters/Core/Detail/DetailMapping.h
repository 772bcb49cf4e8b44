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
#include "VectorView.h"

namespace pointdetail
{

/// Where a mapping writes: n xyz triples of positions and, when either is not null, of unit
/// normals (doubles, or floats as VTK keeps normals). A VTK array's own buffer can be one.
struct MappingOutput
{
  double* Points = nullptr;
  double* Normals = nullptr;
  float* FloatNormals = nullptr;
};

class DetailMapping
{
public:
  /// `normalCoefficients` (from extraction) may be empty: mapped normals are then the base
  /// surface's. The mapper reads the views' storage, which must outlive it (a VTK array's, or a
  /// Points2/Points3's: not a temporary).
  DetailMapping(PointsView2 uv, PointsView3 detail, PointsView3 normalCoefficients);

  /// Maps every point. `normals` is filled when not null.
  void Map(const BSplineLattice& lattice, double scale, Points3& points, Points3* normals) const;
  /// Maps every point into `output`, which holds as many points as the mapper.
  void Map(const BSplineLattice& lattice, double scale, const MappingOutput& output) const;

  /// Re-maps only the points carried by control points that differ between `previous` and
  /// `current` (same lattice shape required); returns how many points were updated, and lists
  /// them in `updatedPoints` when given (so a caller can copy just those on).
  std::size_t Update(const BSplineLattice& previous, const BSplineLattice& current, double scale,
    Points3& points, Points3* normals, std::vector<Index>* updatedPoints = nullptr);
  std::size_t Update(const BSplineLattice& previous, const BSplineLattice& current, double scale,
    const MappingOutput& output, std::vector<Index>* updatedPoints = nullptr);

  /// Re-maps the points carried by the given control points (storage indices).
  std::size_t UpdateControlPoints(const BSplineLattice& current, const std::vector<int>& changed,
    double scale, Points3& points, Points3* normals, std::vector<Index>* updatedPoints = nullptr);
  std::size_t UpdateControlPoints(const BSplineLattice& current, const std::vector<int>& changed,
    double scale, const MappingOutput& output, std::vector<Index>* updatedPoints = nullptr);

  std::size_t Size() const { return this->UV.size(); }

private:
  // maps points first .. first + count, or indices[0 .. count) when `indices` is not null
  void MapPoints(const BSplineLattice& lattice, const Index* indices, std::size_t first,
    std::size_t count, double scale, const MappingOutput& output) const;
  void BuildBuckets(const BSplineLattice& lattice);

  PointsView2 UV;
  PointsView3 Detail;
  PointsView3 NormalCoefficients;

  // points grouped by span: span (I,J) holds BucketPoints[BucketOffsets[k] .. [k+1]), k = I + J m
  int BucketSpansU = 0;
  int BucketSpansV = 0;
  std::array<double, 4> BucketBounds{ 0, 0, 0, 0 };
  std::vector<Index> BucketOffsets;
  std::vector<Index> BucketPoints;
};

} // namespace pointdetail
