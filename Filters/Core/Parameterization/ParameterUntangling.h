// PointDetail core: removing the fold-overs a parameterization leaves.
//
// With faces (a scan's mesh, consistently wound) every face must turn the same way in UV; faces
// that turn against the majority are folded over. Without faces (a point cloud) the triangles
// are those of the Delaunay triangulation of UV, and a triangle is folded over when its 3D
// triangle faces away from the point normals (looked for window by window, a thousand points
// each, so that no large patch is triangulated at once). Around each folded triangle the free
// vertices (two rings of them) move, pass after pass, to the inverse-distance average of their
// neighbours (the mesh's, or the k nearest in 3D): Tutte's convex-combination step, local to
// the defects. The loop's points slide along the rectangle's sides, its corners stay. On a
// mesh, coincident points are one vertex, and what the local steps leave goes to Tutte's
// embedding of the whole mesh.
#pragma once

#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

struct UntanglingReport
{
  Index Triangles = 0; // checked (the faces; the Delaunay triangles not skipped)
  Index Before = 0;    // folded triangles
  Index After = 0;
  int Passes = 0;
};

/// Folded over in more than this fraction of its triangles after untangling, a patch is no
/// disk: it holds overlapping or nested sheets (the two sides of a thin part, teeth inside a
/// mouth) that no parameterization lays flat. The legitimate folds measured on the scans stay
/// near a hundredth.
constexpr double FoldedPatchFraction = 0.1;

/// `fixed` as for UntangleOverPoints: 0 free, 1 fixed, 2 sliding along the side of the
/// rectangle `bounds` it lies on.
UntanglingReport UntangleOverMesh(Points2& uv, const Points3& points,
  const std::vector<std::array<Index, 3>>& triangles, const std::vector<char>& fixed,
  const std::array<double, 4>& bounds = { 0.0, 1.0, 0.0, 1.0 }, int maximumPasses = 50);

/// The same for a point cloud: the Delaunay triangles of `uv` checked against `normals`
/// (those with an edge longer than `maximumEdge` in 3D, across the rectangle's corners, and
/// those too thin to have an orientation are not; see CountFoldOvers), the Tutte steps over
/// the `neighbours` nearest points in 3D. `maximumEdge` 0: eight times the median distance to
/// those neighbours (over a sample). `fixed`: 0 a free point, 1 a fixed one (the corners), 2 one
/// that slides along the side of the rectangle `bounds` it lies on (the boundary loop: a loop that
/// zigzags in 3D folds the triangles along it, which only its own points can undo).
UntanglingReport UntangleOverPoints(Points2& uv, const Points3& points, const Points3& normals,
  const std::vector<char>& fixed, int neighbors, double maximumEdge,
  const std::array<double, 4>& bounds = { 0.0, 1.0, 0.0, 1.0 }, int maximumPasses = 30);

} // namespace pointdetail
