// PointDetail core, patch selection: the symmetric neighbour graph of the active points of a
// patch Neighbourhood, in compressed rows.
//
// Not a NeighborGraph: its vertices are the local points, its indices 32 bits wide, and it
// leaves out the points that cannot belong to the patch (the edge lengths are not kept either).
#pragma once

#include "PatchNeighbourhood.h"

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
Graph BuildGraph(const Neighbourhood& hood);

} // namespace pointdetail::patch
