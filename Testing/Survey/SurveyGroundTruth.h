// PointDetail patch survey: what a patch really is, from the model's own faces.
//
// The stages under survey never see these faces (a cloud's run gets the bare points); the
// faces say whether a geodesic disk is a topological disk and whether the parameterization
// turned any of them over.
#pragma once

#include "Types.h"

#include <array>
#include <string>
#include <vector>

namespace pointdetail::survey
{

using Triangle = std::array<Index, 3>;
using Triangles = std::vector<Triangle>;

struct TriangleMesh
{
  Points3 Points;
  Triangles Faces;
};

/// Why a mesh cannot be surveyed as a surface, empty when it can: a face with a repeated
/// vertex, or an edge of more than two faces.
std::string NonManifoldReason(const TriangleMesh& mesh);

/// Shortest paths from `seed` along the mesh's edges (infinite where unreachable).
std::vector<double> EdgeGeodesics(const TriangleMesh& mesh, Index seed);

/// The faces whose three vertices lie within `radius` of the seed.
Triangles FacesWithin(const TriangleMesh& mesh, const std::vector<double>& distance, double radius);

struct DiskVerdict
{
  bool Disk = false;
  Index Vertices = 0;
  std::string Why; // what it is instead, when not a disk
};

/// Whether `faces` form a topological disk: connected, every edge in at most two of them, every
/// vertex's faces one fan, Euler characteristic 1, and one boundary loop.
DiskVerdict CheckDisk(const Triangles& faces);

struct FoldCount
{
  Index Checked = 0;             // faces with an orientation to keep
  Index Folded = 0;              // of those, turning against the others in UV
  std::vector<char> FoldedFaces; // per face given: 1 when it folds
};

/// A face too thin to have an orientation worth keeping: the area of the triangle is below this
/// fraction of the sum of the squares of two of its edges (about a 3 degree angle).
constexpr double SliverRatio = 0.05;

/// The faces (indices into `uv`) that turn against the others in UV. Faces are first oriented
/// alike by walking across shared edges (the model's own winding may be inconsistent); in each
/// connected part, the majority's turn is the right one. Faces with all three corners on the
/// loop (`onLoop`), and slivers by their `shape` (3D positions, or the true parameters with z
/// 0), are not counted: the first lie flat along the rectangle's sides, the second have no turn
/// that the sampling could not flip.
FoldCount CountFolds(
  const Triangles& faces, const Points2& uv, const std::vector<char>& onLoop, const Points3& shape);

/// `onLoop` (one flag per point) with every point at the place of a loop point on the loop too:
/// a mesh with a point per face corner carries the loop's BoundaryIndex on one of the points
/// at a place, and its faces use the others.
std::vector<char> WithCopiesOnLoop(const Points3& points, std::vector<char> onLoop);

} // namespace pointdetail::survey
