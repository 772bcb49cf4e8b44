// PointDetail core: a neighbour graph of a point-sampled surface that is planar where the
// sampling is good: each point is joined to the points of its local Delaunay 1-ring.
//
// Why: with plain k-nearest neighbourhoods the graph of a point cloud is not planar, and
// Tutte's guarantee behind the Floater-Reimers parameterization (convex combinations on a
// planar graph with a convex boundary give an embedding) does not apply; fold-overs appear
// near the boundary. Restricting each point to the Delaunay neighbours of its projected
// k-neighbourhood (in its tangent plane) removes the crossing edges, so the union of the
// local rings is, in practice, a triangulation of the surface.
#pragma once

#include "NeighborGraph.h"
#include "Types.h"

namespace pointdetail
{

/// `normals` give each point's tangent plane (estimate them when missing); `k` nearest points
/// are the candidates for the ring. The result is symmetric (j in ring(i) or i in ring(j)).
NeighborGraph LocalDelaunayGraph(const Points3& points, const Points3& normals, int k);

/// Convex-combination weights of each point over its local Delaunay ring: row i holds
/// Targets[Offsets[i] .. Offsets[i+1]) with Weights summing to 1.
struct ConvexWeights
{
  std::vector<Index> Offsets{ 0 };
  std::vector<Index> Targets;
  std::vector<double> Weights;
};

/// Mean value coordinates (Floater 2003) of every point with respect to its ring, ordered by
/// angle in its tangent plane: strictly positive, and they reproduce the point from its
/// neighbours in that plane, which keeps the parameterization close to the surface's local
/// shape (reciprocal-distance weights do not, and distort irregular scans until triangles
/// flip). Points whose ring does not surround them (a gap of half a turn or more) get
/// reciprocal-distance weights over the ring instead.
ConvexWeights MeanValueRingWeights(const Points3& points, const Points3& normals, int k);

/// The positions in `candidates` of the Delaunay neighbours of the origin among them (2D,
/// the origin not included in `candidates`). Exposed for tests.
std::vector<int> DelaunayNeighborsOfOrigin(const Points2& candidates);

} // namespace pointdetail
