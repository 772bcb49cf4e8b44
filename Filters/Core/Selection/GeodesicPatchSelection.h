// PointDetail core: selection of a disk-like patch of a point cloud with an ordered boundary
// (stage 1 of the pipeline).
//
// The patch is either the geodesic disk of a radius around a seed point, or a set of points
// the caller marked. Everything after this stage (the parameterization onto a rectangle) needs
// a topological disk with its boundary as one closed loop, so this stage either delivers that
// or says why it cannot.
#pragma once

#include "PatchSelection.h"
#include "Progress.h"
#include "Types.h"

namespace pointdetail
{

/// Selects the patch. `normals` may be empty or hold one normal per point, right at least up to
/// sign. Missing (or zero) normals are estimated by principal component analysis of the k
/// nearest neighbours, for the patch points only; the seed's then points away from the cloud's
/// centroid when the seed lies clearly off it along its normal (outwards on a closed surface),
/// else along its largest component (up for a horizontal sheet). Either way all patch normals
/// are then oriented like the seed's, along the shortest-path tree, or along a
/// maximum-agreement tree where that leaves neighbours disagreeing.
///
/// Geodesic distances are shortest paths along the symmetric k-nearest-neighbour graph with
/// short any-angle shortcuts (on a plane about 1% long on average and at most 4%, where plain
/// graph paths are up to 8% long). The rim (points with a graph neighbour outside the
/// patch, and points on an edge of the sampled surface) is ordered by polar angle around the
/// seed in a planar map of the patch: its projection onto its mean tangent plane when it is a
/// height field over it, else its discrete exponential map; the other map is tried when the
/// loop fails in the first. The loop is then mended in the local tangent planes: zigzags put
/// in order, shallow dips filled, patch points just outside a step taken into the loop or
/// dropped (see BoundaryLoopRepair). A boundary step may bridge the mouth of a narrow notch of
/// unselected surface, never empty space. With ReconstructBoundary, the loop is then the outer
/// boundary of a surface reconstructed over a band along the rim, when there is one.
///
/// Coincident input points (a mesh with a point per triangle corner) are merged while
/// selecting and all returned. Only the points within a Euclidean ball of the radius (or the
/// bounding box of the marked points), plus a margin for their neighbour lists, are looked at,
/// so a small patch of a large cloud is cheap.
///
/// On a mesh (Faces), the result then follows the faces, see PatchSelectionOptions::Faces; it
/// throws when the seed's part of the mesh is closed within the radius (a separate piece). A
/// point cloud follows the faces of a surface reconstructed through the points around the seed
/// likewise (ReconstructSurface), and is selected by its rim where they give no disk.
///
/// Throws Error when the input is unusable (fewer than 10 points, non-finite values, a radius
/// that is not positive and finite, a seed point farther from the model than the radius, fewer
/// than 3 neighbours, coincident or collinear points, a marked set that is empty or not connected)
/// or when the patch is not disk-like (it covers a closed component, its rim does not go round the
/// seed, or its boundary jumps across a gap).
PatchSelection SelectGeodesicPatch(const Points3& points, const Points3& normals,
  const PatchSelectionOptions& options, const ProgressFunction& progress = nullptr);

} // namespace pointdetail
