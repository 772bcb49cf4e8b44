// PointDetail core: geometric detail transfer from a source patch M onto a target patch N
// (Xiao et al. 2007, section 5).
//
// Both patches are parameterized onto the unit square. Their base surfaces M~ and N~ are fitted
// with the same number of levels: what is finer than those levels is the detail that moves
// (multiresolution: fewer levels move the medium frequencies too, more levels only the finest).
// Every source point's detail (u, v, r, s, t) over M~ is placed on N~ at the same (u, v):
//
//     q = N~(u,v) + w (r N~_u + s N~_v + t n~),
//
// w the ratio of the two base surfaces' sizes, sqrt(area N~ / area M~), unless given. The result
// resamples the target with the source's samples; the target's own points only fix its base
// surface. Optional:
// - feature pairs: where the detail lands is warped (ParameterWarp) so that each source
//   feature lands on its target feature's (u, v) (the detail being a height over M~, this is
//   M~ rebuilt over the warped parameters);
// - a transition belt: with a blending function F over the domain, the placed detail is
//   (1 - F) D_N + F w D_M, D_N the target's own detail there, so that the transferred region
//   meets the rest of the target without a seam.
#pragma once

#include "BSplineLattice.h"
#include "BlendingFunction.h"
#include "Progress.h"
#include "TransferSupport.h"
#include "Types.h"

#include <optional>
#include <vector>

namespace pointdetail
{

struct DetailTransferOptions
{
  int Levels = 4;                              // of both base surfaces
  int InitialSpans = 2;                        // of their coarsest level
  double Smoothing = DefaultTransferSmoothing; // of both (TransferSupport.h)
  double Scale = 0.0;                          // w; 0 chooses sqrt(area N~ / area M~)
  std::optional<BlendingFunction> Belt;        // none: the source's detail everywhere
  Points2 SourceFeatures;                      // parameters of feature points on the source ...
  Points2 TargetFeatures; // ... and of their partners on the target (same count)
  /// Or the source features as source points: their foot points on M~, where their detail
  /// lies, are the parameters (used when not empty, instead of SourceFeatures).
  IndexList SourceFeaturePoints;
};

struct DetailTransferResult
{
  // one per source point
  Points2 UV;           // where it lands in the target's domain (its foot point on M~, warped)
  Points3 Points;       // on the target
  Points3 Normals;      // carried from the source's normals (when given), else N~'s
  Points3 SourceDetail; // (r, s, t) over M~, before scaling
  Points3 TargetDetail; // the target's own detail at UV (zero without a belt)
  Points3 Detail;       // as placed on N~: (1 - F) TargetDetail + F w SourceDetail
  std::vector<double> BlendWeight; // F (1 without a belt)
  double Scale = 1.0;
  double SmallestWarpJacobian = 1.0; // of the feature warp (1 without features)
  BSplineLattice SourceBase;
  BSplineLattice TargetBase;
};

/// Transfers the detail of `source` (parameters `sourceUV`, optional normals) onto the target
/// (points and parameters). Throws Error on bad input.
DetailTransferResult TransferDetail(const Points3& source, const Points2& sourceUV,
  const Points3& sourceNormals, const Points3& target, const Points2& targetUV,
  const DetailTransferOptions& options, const ProgressFunction& progress = nullptr);

} // namespace pointdetail
