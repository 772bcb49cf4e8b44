// PointDetail core: unit normals of a point cloud by local principal component analysis,
// oriented consistently over the neighbour graph (Hoppe et al. 1992).
#pragma once

#include "NeighborGraph.h"
#include "Types.h"

namespace pointdetail
{

/// The normal of each point is the eigenvector of the smallest eigenvalue of the covariance of
/// its k nearest neighbours. Orientation is propagated along a maximum-agreement spanning tree
/// of `graph`, starting in every connected component from its point of largest x, whose normal
/// is made to point towards +x (outwards on a closed surface).
Points3 EstimateNormals(const Points3& points, int k, const NeighborGraph& graph);

/// Flips normals so that neighbours agree, propagating from the normal each component already
/// has at its point of largest x. For normals that are right up to sign.
void OrientNormals(const Points3& points, const NeighborGraph& graph, Points3& normals);

} // namespace pointdetail
