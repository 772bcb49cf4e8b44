// PointDetail core, patch selection: geodesic distances, as shortest paths along the patch
// Graph with short any-angle shortcuts.
#pragma once

#include "PatchGraph.h"
#include "PatchNeighborhood.h"

#include <limits>
#include <vector>

namespace pointdetail::patch
{

/// The distance of the vertices a search does not reach.
constexpr double Infinity = std::numeric_limits<double>::infinity();

struct ShortestPaths
{
  std::vector<double> Distance;   // Infinity where not reached
  std::vector<LocalIndex> Parent; // -1 at the sources and where not reached
  std::vector<LocalIndex> Order;  // the reached vertices, parents before children
};

/// Dijkstra from `sources` over the vertices with allowed[v] (all when empty), up to distance
/// `limit`. With the any-angle shortcut of Theta*, a vertex may take its predecessor's parent
/// as its own parent when the straight segment is at most twice the predecessor's neighbour
/// reach: this removes most of the metrication error of a k-nearest graph (8% on a regular grid
/// with k = 10) while every segment stays a few spacings long, short enough to follow the
/// surface.
ShortestPaths ComputeShortestPaths(const Graph& graph, const Neighborhood& hood,
  const std::vector<LocalIndex>& sources, double limit, const std::vector<char>& allowed);

} // namespace pointdetail::patch
