// PointDetail core: the geometric detail of points over a base surface, as local affine
// coordinates (u, v, r, s, t):  p = f(u,v) + r f_u(u,v) + s f_v(u,v) + t n(u,v),
// n the unit normal f_u x f_v / |f_u x f_v|.
//
// Why the unit normal: a bump's height t then stays its height when the base is stretched or
// bent; with the unnormalised f_u x f_v it would scale with the base's area change.
//
// Why the foot point: with a point's own parameter from the parameterization, d = p - f(u,v)
// has a tangential part wherever the base surface does not sit right under the point (always,
// for a coarse base). Carried in the affine frame, that part is divided by |f_u| and |f_v|,
// which nearly vanish near the rectangle's corners (a disk mapped onto a square), and it
// flies off when the base is edited. Moving (u,v) to the foot point of p on the base makes d
// normal to it: r = s = 0 up to the convergence of the projection, the detail is a height over
// the base, and the frame's conditioning no longer matters.
#pragma once

#include "BSplineLattice.h"
#include "DetailExtractionResult.h"
#include "Progress.h"
#include "Types.h"

namespace pointdetail
{

/// Detail of every point `xyz` with parameter `uv` over `lattice`. `normals` may be empty;
/// otherwise the result carries each point's normal so that mapping can transform it.
DetailExtractionResult ExtractDetail(const BSplineLattice& lattice, const Points2& uv,
  const Points3& xyz, const Points3& normals, const DetailExtractionOptions& options,
  const ProgressFunction& progress = nullptr);

/// The point of parameter (u,v) with detail (r,s,t) over `lattice`, detail scaled by `scale`.
Vector3 ReconstructPoint(
  const BSplineLattice& lattice, const Vector2& uv, const Vector3& detail, double scale = 1.0);

/// Foot point of p on the lattice by Newton's method from `start`, kept within the domain grown
/// by `margin` spans. `sample`, when given, receives the surface there.
Vector2 ProjectOntoSurface(const BSplineLattice& lattice, const Vector3& p, const Vector2& start,
  double margin, int maximumIterations, SurfaceSample* sample = nullptr);

/// The parameter of the base surface point nearest to p (within the domain): the nearest of a
/// grid of samples, refined by projection.
Vector2 NearestParameter(const BSplineLattice& lattice, const Vector3& p);

} // namespace pointdetail
