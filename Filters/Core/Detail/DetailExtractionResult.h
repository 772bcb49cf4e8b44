// PointDetail core: what the detail extraction is asked and what it delivers: every point's
// local affine coordinates (u, v, r, s, t) over a base surface. The algorithm, and why it works
// as it does, is DetailExtraction.h.
#pragma once

#include "Types.h"

#include <cstddef>

namespace pointdetail
{

struct DetailExtractionOptions
{
  /// Move each point's parameter to its foot point on the base surface (see above).
  bool ProjectToBaseSurface = true;
  /// How far, in spans, the foot point may leave the parameter domain. The base surface is
  /// continued by its border polynomials, so rim points outside it still get a normal offset.
  /// Two spans hold the foot point of every point of a least-squares base over 57 patches of
  /// CGAL's sample meshes; half a span left 0.7% of them short on MBA's shrunken 2-level base.
  double DomainMargin = 2.0;
  /// Newton steps per point; most converge in three or four, a point far off a coarse curved
  /// base travels for twenty.
  int MaximumIterations = 40;
};

struct DetailExtractionResult
{
  Points2 UV;                           // the parameter the detail refers to
  Points3 Detail;                       // (r, s, t)
  Points3 NormalCoefficients;           // [f_u f_v n]^T n_p, to carry the point's normal (if given)
  std::size_t DegenerateFrames = 0;     // points where f_u, f_v, n were not independent
  double MaximumTangentialOffset = 0.0; // largest |r f_u + s f_v| after projection
  // points whose foot point was not reached (held at the domain's margin): their offset keeps a
  // tangential part beyond 1e-9 of the base surface's size
  std::size_t TangentialPoints = 0;
};

} // namespace pointdetail
