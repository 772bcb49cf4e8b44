// PointDetail core, patch selection: the points near the patch, copied with their own k-d
// tree, and the k nearest neighbours of those that may belong to the patch (the active ones).
//
// Only this neighbourhood is ever looked at, so a small patch of a huge cloud costs little more
// than one pass over the cloud. Coincident input points (e.g. a mesh split along texture seams)
// are merged into one local point: otherwise they would fill each other's neighbour lists and
// cut the graph apart.
#pragma once

#include "KdTree.h"
#include "Types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pointdetail::patch
{

/// Indices into the points near the patch; 32 bits halve the memory of the neighbour lists.
using LocalIndex = std::int32_t;

struct Neighborhood
{
  IndexList Ids; // local -> input index (the first of coincident points); active ones first
  Points3 Points;
  std::size_t ActiveCount = 0;
  int K = 0;
  std::vector<LocalIndex> Nearest; // K per active point, nearest first, -1 when fewer exist
  std::vector<double> Spacing;     // mean distance to the K nearest, per active point
  std::vector<double> Reach;       // distance to the K-th nearest, per active point
  KdTree3 Tree;                    // over Points
  // with coincident points: the input indices merged into local point i are
  // Members[MemberOffsets[i] .. MemberOffsets[i + 1]); both empty otherwise
  std::vector<std::int64_t> MemberOffsets;
  IndexList Members;

  LocalIndex Neighbor(std::size_t i, int j) const
  {
    return this->Nearest[i * static_cast<std::size_t>(this->K) + static_cast<std::size_t>(j)];
  }
};

/// The local point each of `inputCount` input points is (or was merged into), -1 for those
/// outside the neighbourhood.
std::vector<LocalIndex> LocalOfInput(const Neighborhood& hood, std::size_t inputCount);

/// The neighbourhood of a geodesic disk of `radius` around `seed`: the active points are those
/// within the Euclidean ball of the radius, which holds the disk (a graph path is never shorter
/// than the chord). With `partOfLargerCloud`, `points` are a region of a larger cloud (gathered
/// from several processes): a region holding them all is not taken for the whole cloud.
/// `marginUsed` receives how far beyond the ball the neighbour lists reached.
Neighborhood GatherDiskNeighborhood(const Points3& points, int k, const Vector3& seed,
  double radius, bool partOfLargerCloud = false, double* marginUsed = nullptr);

/// The neighbourhood of the marked points (one flag per input point), which are the active
/// ones. Throws Error when fewer than MinimumPatchPoints are marked.
/// `partOfLargerCloud` and `marginUsed` (beyond the marked points' bounding box) as above.
Neighborhood GatherMarkedNeighborhood(const Points3& points, int k, const std::vector<char>& marked,
  bool partOfLargerCloud = false, double* marginUsed = nullptr);

} // namespace pointdetail::patch
