// PointDetail core: faces wound alike.
//
// Meshes from the wild are not always wound consistently (CGAL's sample data has several whose
// faces turn either way). Checks that count the faces turning against the majority in UV need
// one winding: each face then runs every edge the other way from its neighbour across it.
#pragma once

#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

/// Reverses faces so that neighbours across an edge (shared by exactly two faces) run it in
/// opposite directions, walking each edge-connected part from its first face, which keeps its
/// winding. Parts that cannot be wound alike (a Moebius strip) keep what the walk reached
/// first. Returns the number of faces reversed.
Index WindFacesAlike(std::vector<std::array<Index, 3>>& faces);

} // namespace pointdetail
