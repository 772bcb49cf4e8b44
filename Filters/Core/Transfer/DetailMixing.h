// PointDetail core: detail mixing, a weighted combination of the details of two sources placed
// on one target (Xiao et al. 2007, section 5).
//
// All three patches are parameterized onto the unit square and get base surfaces of the same
// number of levels. At each target point's foot point (u, v) on its base N~, the details of
// both sources (each read at (u, v) by linear interpolation over its own samples, and scaled by
// the ratio of its base surface's size to N~'s) are combined:
//
//     q = N~(u,v) + alpha w_1 D_1(u,v) + (1 - alpha) w_2 D_2(u,v)
//
// in N~'s frame. The target keeps its own sampling and shape; its own detail gives way to the
// mix. alpha = 1 is a transfer of the first source's detail onto the target's samples.
#pragma once

#include "BSplineLattice.h"
#include "Progress.h"
#include "TransferSupport.h"
#include "Types.h"

namespace pointdetail
{

struct DetailMixOptions
{
  int Levels = 4;
  int InitialSpans = 2;
  double Smoothing = DefaultTransferSmoothing; // of the three bases (TransferSupport.h)
  double Weight = 0.5;                         // alpha, of the first source
  double FirstScale = 0.0;                     // w_1; 0 chooses it from the base surfaces' sizes
  double SecondScale = 0.0;                    // w_2
};

struct DetailMixResult
{
  // one per target point
  Points2 UV;           // its foot point on N~
  Points3 Points;       // with the mixed detail
  Points3 Normals;      // N~'s
  Points3 Detail;       // as placed
  Points3 FirstDetail;  // w_1 D_1 there
  Points3 SecondDetail; // w_2 D_2 there
  double FirstScale = 1.0;
  double SecondScale = 1.0;
  BSplineLattice TargetBase;
};

DetailMixResult MixDetails(const Points3& target, const Points2& targetUV, const Points3& first,
  const Points2& firstUV, const Points3& second, const Points2& secondUV,
  const DetailMixOptions& options, const ProgressFunction& progress = nullptr);

} // namespace pointdetail
