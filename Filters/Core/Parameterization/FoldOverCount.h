// PointDetail core: how far a parameterization is from being one-to-one.
//
// A point cloud has no triangles to check, so the check builds them: the Delaunay triangulation
// of the parameters (CGAL). A parameterization without fold-overs maps every such triangle to a
// 3D triangle on the same side as the surface normals; a fold-over flips some of them.
#pragma once

#include "Types.h"

#include <array>

namespace pointdetail
{

struct FoldOverReport
{
  Index Triangles = 0;  // triangles checked
  Index Flipped = 0;    // 3D triangles whose normal opposes the point normals
  Index Degenerate = 0; // nearly collinear in 3D: no orientation to check (not counted above)
};

/// A 3D triangle whose area, projected on the tangent plane, is below this fraction of the
/// sum of the squares of its two edges from the first vertex (about a 3 degree angle) has
/// no orientation that sampling noise could not flip: three nearly collinear samples on a
/// curved surface. Such triangles are reported as degenerate, not as fold-overs.
constexpr double DegenerateTriangleRatio = 0.05;

/// Triangulates `uv` (Delaunay) and checks each triangle's 3D orientation against `normals`.
/// Triangles with an edge longer than `maximumEdge` in 3D (0: no limit) are skipped: across
/// the rectangle's corners the Delaunay triangulation joins points that are far apart on the
/// surface, and such triangles say nothing about the map.
FoldOverReport CountFoldOvers(
  const Points3& points, const Points3& normals, const Points2& uv, double maximumEdge = 0.0);

/// The Delaunay triangles of `uv` that CountFoldOvers counts as flipped; `checked`, when
/// given, receives the number of triangles checked. With a `window` (umin, umax, vmin, vmax),
/// only the triangles whose centroid lies in it (up to its upper ends) are checked: the
/// points' triangulation is then the part of a larger one around the window.
std::vector<std::array<Index, 3>> FlippedTriangles(const Points3& points, const Points3& normals,
  const Points2& uv, double maximumEdge = 0.0, Index* checked = nullptr,
  const std::array<double, 4>* window = nullptr);

/// The same check on given triangles (a mesh's faces, as triples of point indices).
FoldOverReport CountFoldOvers(const Points3& points, const Points3& normals, const Points2& uv,
  const std::vector<std::array<Index, 3>>& triangles);

/// The check without normals, for the faces of a consistently wound mesh: all of them must turn
/// the same way in UV, and those that turn against the majority are the fold-overs (exact
/// where estimated normals are unreliable: thin, sharp or low-poly parts). Triangles that are
/// collinear in UV count as degenerate.
FoldOverReport CountUVOrientationFlips(
  const Points2& uv, const std::vector<std::array<Index, 3>>& triangles);

/// The check of parameters made one-to-one over faces that may not be the surface the points
/// sample (reconstructed through a cloud): the Delaunay triangles of `uv` checked against the
/// faces' normals at the points, turned to the side the faces go counter-clockwise in UV.
/// Triangles with an edge over 4 median face edges in 3D, or with two corners `onLoop`, are left
/// out: across the rectangle's corners and along its sides the triangulation joins points that
/// are not neighbours on the surface.
FoldOverReport CountFoldsAgainstFaces(const Points3& points,
  const std::vector<std::array<Index, 3>>& faces, const std::vector<char>& onLoop,
  const Points2& uv);

} // namespace pointdetail
