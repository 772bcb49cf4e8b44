// PointDetail core: meshless parameterization of a disk-like point patch onto a rectangle
// (Floater & Reimers, "Meshless parameterization and surface reconstruction", 2001), with the
// hybrid acceleration of Xiao et al. 2007.
//
// The boundary loop goes onto the rectangle's sides by chord length. Every interior point is
// made a convex combination of its neighbours, the Delaunay ring of its k nearest points in its
// tangent plane, and the sparse system is solved. The weights are mean value coordinates
// (shape-preserving: fewest fold-overs on irregular scans) or reciprocal distances (the simple
// choice of Floater & Reimers; symmetric, so the system is positive definite and solves faster).
// Hybrid scheme: only a simplified subset (boundary included) is solved; every other point is
// then a convex combination of the parameters of subset points: the barycentric coordinates of
// its projection onto the subset's triangulation (see ConvexEmbedding).
#pragma once

#include "Progress.h"
#include "Types.h"

#include <array>

namespace pointdetail
{

enum class MeshlessWeights
{
  MeanValue,
  ReciprocalDistance
};

struct MeshlessParameterizationOptions
{
  MeshlessWeights Weights = MeshlessWeights::MeanValue;
  int NumberOfNeighbors = 10;     // neighbourhood of the solved points
  Index SimplifiedPointCount = 0; // size of the solved subset; 0 = solve every point
  std::array<double, 4> Bounds{ 0.0, 1.0, 0.0, 1.0 }; // the rectangle (umin, umax, vmin, vmax)
  /// Positions in the boundary loop of the corners (umin,vmin), (umax,vmin), (umax,vmax),
  /// (umin,vmax); all -1 to choose them automatically.
  std::array<Index, 4> Corners{ -1, -1, -1, -1 };
};

struct MeshlessParameterizationResult
{
  Points2 UV;
  std::vector<char> Simplified;  // 1 for the points of the solved subset
  std::array<Index, 4> Corners;  // as used, positions in the boundary loop
  bool LoopReversed = false;     // the loop was clockwise seen from the normals
  Index SolvedPointCount = 0;
};

/// `boundary`: indices of `points` forming the ordered, closed boundary loop. `normals` orient
/// the result (counter-clockwise UV = the normals' side); may be empty, then the loop's own
/// orientation is kept.
MeshlessParameterizationResult ParameterizeMeshless(const Points3& points, const Points3& normals,
  const IndexList& boundary, const MeshlessParameterizationOptions& options,
  const ProgressFunction& progress = nullptr);

} // namespace pointdetail
