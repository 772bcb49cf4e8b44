// PointDetail core: the symmetric k-nearest-neighbour graph of a point set.
//
// Point clouds have no connectivity; the geodesic selection, the normal orientation and the
// meshless parameterization all walk this graph instead. Stored in compressed rows.
#pragma once

#include "Types.h"

namespace pointdetail
{

class NeighborGraph
{
public:
  /// Connects every point to its k nearest others, then adds the reverse of every edge, so
  /// that j is a neighbour of i exactly when i is a neighbour of j. Coincident points are
  /// neighbours at distance zero.
  static NeighborGraph KNearest(const Points3& points, int k);

  /// The graph of the given directed edges (i, j), made symmetric, duplicates removed, with
  /// the Euclidean length of each edge.
  static NeighborGraph FromEdges(const Points3& points, std::vector<std::pair<Index, Index>> edges);

  Index NumberOfVertices() const { return static_cast<Index>(this->Offsets.size()) - 1; }
  Index NumberOfEdges() const { return static_cast<Index>(this->Targets.size()); }

  /// Neighbours of vertex i are Targets[Offsets[i] .. Offsets[i+1]), with the Euclidean
  /// length of each edge in Lengths.
  std::vector<Index> Offsets{ 0 };
  std::vector<Index> Targets;
  std::vector<double> Lengths;

  Index Degree(Index i) const { return this->Offsets[i + 1] - this->Offsets[i]; }

  /// Connected components: a label per vertex, labels 0..count-1; returns count.
  Index ConnectedComponents(std::vector<Index>& labels) const;
};

} // namespace pointdetail
