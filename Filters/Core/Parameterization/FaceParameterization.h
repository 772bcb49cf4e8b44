// PointDetail core: the parameterization of a mesh patch over its own faces (Floater 2003).
//
// The meshless solve treats a mesh as points: its local Delaunay rings are only "in practice"
// a planar graph, and where they are not, faces fold. A mesh patch that is a triangulated disk
// needs no rings: every inner vertex becomes the mean value combination of its neighbours over
// the faces, whose weights are positive (angles of a triangle are below pi), and by Tutte's and
// Floater's theorems the map of a disk with its boundary on a convex polygon (the rectangle) is
// one-to-one. Holes of the scan inside the patch are closed for the solve by a fan around a
// vertex at the hole's centroid, so that their edges are inner too.
#pragma once

#include "Types.h"

#include <array>
#include <string>
#include <vector>

namespace pointdetail
{

struct FaceParameterizationReport
{
  bool Solved = false;
  std::string Why; // when not: what keeps the faces from being a disk bounded by the loop
  Index Holes = 0; // boundary loops of the faces besides the outer one, closed for the solve
  Index Unknowns = 0;
};

struct FaceParameterizationOptions
{
  /// Systems of more unknowns are solved iteratively (BiCGSTAB, at most MaximumIterations
  /// steps), smaller ones by a sparse factorisation; either way the solution must satisfy the
  /// system to a relative residual of 1e-6, else the patch is not solved.
  Index DirectSolverLimit = 300000;
  int MaximumIterations = 10000;
};

/// `faces`: triangles over `points` (coincident points are one vertex: the first of them);
/// `fixed`: non-zero for the boundary loop's points, whose entries of `uv` are kept (on the
/// rectangle). Every other vertex of the faces gets its mean value embedding in `uv`, and
/// coincident points their first's; points in no face keep theirs. Not solved when the faces
/// are not a manifold disk bounded by the loop (an edge of more than two faces, a boundary that
/// touches itself, loop points off the faces' boundary or on a hole's, a handle, pieces apart
/// from the loop's); `uv` may then hold the loop's values copied to coincident points.
FaceParameterizationReport ParameterizeOverFaces(const Points3& points,
  const std::vector<std::array<Index, 3>>& faces, const std::vector<char>& fixed, Points2& uv,
  const FaceParameterizationOptions& options = {});

} // namespace pointdetail
