// PointDetail core: a triangulated disk of points made to follow their surface by edge flips.
//
// A triangulation of a point cloud's first parameters (the Delaunay triangulation of a meshless
// solve) is a disk bounded by the loop, but where that solve folded, its triangles join points
// in the wrong order: in 3D they turn against the normals and are long and thin. Flipping edges
// (Lawson's algorithm, with the angles measured on the surface) keeps the disk a disk, so
// Tutte's and Floater's theorems still give a one-to-one map of it, while its triangles come to
// face the normals and be Delaunay on the surface.
#pragma once

#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

struct SurfaceEdgeFlipReport
{
  Index Flips = 0;
  Index InvertedBefore = 0; // triangles turning against the normals
  Index InvertedAfter = 0;
};

/// Flips the inner edges of `triangles` (over `points`, wound alike) until no flip turns fewer
/// triangles against `normals` (summed over each triangle's corners; a triangle wound
/// counter-clockwise seen from them is right) and, among flips that turn as many, none makes a
/// pair Delaunay on the surface (its two angles opposite the edge summing to more than pi).
/// An edge is never flipped into one the triangles have, into one joining two `fixed` points
/// (the loop's: a chord of the rectangle), nor away from a vertex left with fewer than three
/// edges. The order of the flips, and so the result, depends on the positions alone.
SurfaceEdgeFlipReport FlipTowardSurface(const Points3& points, const Points3& normals,
  std::vector<std::array<Index, 3>>& triangles, const std::vector<char>& fixed);

} // namespace pointdetail
