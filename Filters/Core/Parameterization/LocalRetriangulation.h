// PointDetail core: the triangles of a point cloud's disk that turn against the normals,
// retriangulated where a plane sees them right.
//
// Edge flips (SurfaceEdgeFlips) cannot move a point that a first solve put on the wrong side of
// its neighbours: every triangle round it stays turned over. Around such triangles, the region
// of their corners' triangles (one ring, then wider) is cut out and triangulated again as the
// constrained Delaunay triangulation of its points projected onto the region's mean tangent
// plane, bounded by the region's own boundary, so that the disk stays a disk with the same
// boundary and every new triangle faces the normals whenever that plane sees the region as a
// simple polygon with its points inside.
#pragma once

#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

struct LocalRetriangulationReport
{
  Index Regions = 0;        // retriangulated
  Index InvertedBefore = 0; // triangles turning against the normals
  Index InvertedAfter = 0;
};

/// Retriangulates, pass after pass, the regions round the triangles of `triangles` (over
/// `points`, wound alike: counter-clockwise seen from `normals`) that turn against the normals,
/// where that turns fewer of them; a region is kept whole or replaced whole, its boundary and
/// the disk's loop stay, no edge joins two `fixed` points across the disk or doubles one
/// outside the region. Regions are taken in an order of the positions.
LocalRetriangulationReport RetriangulateInvertedRegions(const Points3& points,
  const Points3& normals, std::vector<std::array<Index, 3>>& triangles,
  const std::vector<char>& fixed);

/// Whether the triangle (a, b, c) of `points` turns against the sum of its corners' `normals`
/// (or is degenerate).
bool TurnsAgainstNormals(const Points3& points, const Points3& normals, Index a, Index b, Index c);

} // namespace pointdetail
