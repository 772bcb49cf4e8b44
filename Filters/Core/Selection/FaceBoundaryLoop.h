// PointDetail core, patch selection: the boundary loop of a mesh patch, from its faces.
//
// On a point cloud the loop is ordered from the rim points (BoundaryLoop). On a mesh that loop
// may skip rim vertices or pass through interior ones, and the faces there then fold over in
// UV however the interior is solved. The faces know the boundary exactly: the edges only one
// of them uses. When those edges make one simple closed loop, the patch is a disk of faces
// bounded by it, and the parameterization's convex combinations with it fixed on the
// rectangle cannot fold a face (Tutte).
#pragma once

#include "PatchSelection.h"
#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

struct FaceBoundary
{
  IndexList Loop;                          // empty: none found
  std::vector<std::array<Index, 3>> Faces; // those the loop bounds
  bool Closed = false;                     // the seed's part has no boundary at all
};

/// The outer boundary of `faces` (triples of positions in the patch): the edges one face uses,
/// chained into a loop counter-clockwise seen from the side `normals` point to, starting at its
/// smallest position. Where the boundary touches itself at a vertex, the fans joined only
/// there are cut off but the largest; then the part of faces joined by edges that holds `seed`
/// is kept (the largest when none does). Of its boundary cycles the loop is the one with the
/// most `preferred` points (the selection's rim loop), the others holes inside. Empty on a
/// non-manifold edge or no face; Closed when the part has no boundary.
FaceBoundary FaceBoundaryLoop(const Points3& points, const Points3& normals,
  std::vector<std::array<Index, 3>> faces, const std::vector<char>& preferred, Index seed);

/// What UseFaceBoundary returns besides the number of points it left out.
constexpr Index Unchanged = -1;  ///< no faces, a non-manifold edge, the seed in no face
constexpr Index ClosedPart = -2; ///< the seed's part of the mesh is closed within the patch

/// Makes `patch` (with `faces` in its positions; `points` the patch's, coincident ones being one
/// vertex) the part of its faces the seed is on, bounded by their outer boundary
/// (FaceBoundaryLoop, preferring the patch's own loop): the points in none of those faces
/// leave the patch, and BoundaryLoop becomes that boundary. Returns how many points left the
/// patch, Unchanged or ClosedPart.
Index UseFaceBoundary(
  PatchSelection& patch, const Points3& points, const std::vector<std::array<Index, 3>>& faces);

} // namespace pointdetail
