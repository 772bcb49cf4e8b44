// PointDetail core, patch selection: the local repair of the boundary loop, in the tangent
// planes of its points.
//
// The loop is ordered and cleaned in one planar map of the whole patch (BoundaryLoop), which
// near the rim can differ from the surface's local geometry: the loop then visits two close
// rim points in the wrong order, or passes inside a patch point. Either way the
// parameterization maps a triangle of the surface there inside out, so the loop is checked
// and mended step by step where the surface is, in its local tangent planes.
#pragma once

#include "PatchNeighborhood.h"
#include "Types.h"

#include <vector>

namespace pointdetail::patch
{

/// A turn of the loop sharper than this (radians, in the tangent plane at the point) doubles
/// back: 140 degrees (homer's rim, where it spikes out to one point and comes back, turns 148).
constexpr double LoopDoublesBack = 140.0 * 3.14159265358979323846 / 180.0;

/// What the repair did (for tests and diagnostics).
struct LoopRepairReport
{
  int Reordered = 0; // windows of the loop put in a shorter order
  int Demoted = 0;   // loop points made interior points
  int Inserted = 0;  // patch points taken into the loop
  int Dropped = 0;   // patch points dropped from the patch
};

/// Repairs `loop` (counter-clockwise seen from `normals`, the oriented normals of the active
/// points) in place, and `inPatch` with it:
///  1. where the loop doubles back (a turn sharper than LoopDoublesBack, or a point whose loop
///     neighbours are closer to each other than to it), the three points around it are put in
///     the order that makes the loop shortest if that removes the sharp turn; otherwise the
///     point is demoted to the interior when the loop poked inwards at it, or dropped from the
///     patch when it stuck out;
///  2. where the loop dips into the patch at a point (a right turn) across a gap of at most
///     2 point spacings with no unselected point in the dip, the point is demoted to the
///     interior: the surface's triangles there span the dip, and the rectangle's straight side
///     would fold them;
///  3. a patch point off the loop on the outer side of a step (within the step's span and a
///     step's length of it, in the tangent plane at the step, with no unselected point between)
///     goes into the loop between the step's ends, farthest first like quickhull, when that
///     keeps the turns below LoopDoublesBack and the steps no longer than before; otherwise it
///     is dropped from the patch. Steps with more patch points outside than a stray few are no
///     boundary in their own tangent plane (a fold, a bridged notch) and are left alone.
/// The loop stays closed, counter-clockwise and made of distinct patch points that bound the
/// patch locally; no step grows longer than it was, or than 2 spacings where a dip is filled.
/// A loop of fewer than 6 points is left alone. Without `fillDips`, step 2 is skipped: a loop
/// that is the boundary of a surface's triangles (BoundaryLoopReconstruction) dips only where
/// the surface does, and a point demoted there is left outside the loop.
LoopRepairReport RepairBoundaryLoop(const Neighborhood& hood, const Points3& normals,
  std::vector<LocalIndex>& loop, std::vector<char>& inPatch, bool fillDips = true);

} // namespace pointdetail::patch
