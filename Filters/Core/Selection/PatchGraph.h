// PointDetail core, patch selection: the symmetric neighbour graph of the active points of a
// patch Neighbourhood, in compressed rows.
//
// Not a NeighborGraph: its vertices are the local points, its indices 32 bits wide, and it
// leaves out the points that cannot belong to the patch (the edge lengths are not kept either).
#pragma once

#include "PatchNeighborhood.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pointdetail::patch
{

struct Graph
{
  std::vector<std::int64_t> Offsets;
  std::vector<LocalIndex> Targets;

  std::size_t Size() const { return this->Offsets.size() - 1; }
};

/// Row i holds the active points among i's k nearest, then the active points that have i among
/// their k nearest but are not among i's.
Graph BuildGraph(const Neighborhood& hood);

/// Adds to `graph` the edges of a mesh's `faces` (triangles of input indices; `inputCount`
/// points in the input) between active points not yet joined, after each row's own: a
/// geodesic on a mesh then also walks its edges, which the nearest neighbours of an anisotropic
/// mesh (long thin faces) leave out, so that the patch holds the faces a disk of that radius has.
void AddMeshEdges(Graph& graph, const Neighborhood& hood,
  const std::vector<std::array<Index, 3>>& faces, std::size_t inputCount);

} // namespace pointdetail::patch
