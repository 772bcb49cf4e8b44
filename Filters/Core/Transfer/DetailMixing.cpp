#include "DetailMixing.h"

#include "DetailExtraction.h"
#include "DetailMapping.h"
#include "Error.h"
#include "MultilevelBSplineFit.h"
#include "Parallel.h"
#include "ParameterDomainInterpolator.h"
#include "TransferSupport.h"

#include <cmath>

namespace pointdetail
{

namespace
{
// a source's detail over its own base surface, and that surface
struct SourceDetail
{
  BSplineLattice Base;
  DetailExtractionResult Detail;
};

SourceDetail DetailOf(const Points3& points, const Points2& uv, const MultilevelFitOptions& fit)
{
  SourceDetail source;
  source.Base = FitMultilevelBSpline(uv, points, {}, fit).Lattice;
  source.Detail = ExtractDetail(source.Base, uv, points, {}, {});
  return source;
}
} // namespace

DetailMixResult MixDetails(const Points3& target, const Points2& targetUV, const Points3& first,
  const Points2& firstUV, const Points3& second, const Points2& secondUV,
  const DetailMixOptions& options, const ProgressFunction& progress)
{
  CheckTransferPatch("target", target, targetUV);
  CheckTransferPatch("first source", first, firstUV);
  CheckTransferPatch("second source", second, secondUV);
  if (!(options.Weight >= 0.0 && options.Weight <= 1.0))
  {
    throw Error("the mixing weight must lie in [0, 1]");
  }
  if (!(options.FirstScale >= 0.0) || !(options.SecondScale >= 0.0) ||
    !std::isfinite(options.FirstScale) || !std::isfinite(options.SecondScale))
  {
    throw Error(
      "the detail scales must be positive (or 0 to choose them from the base surfaces' sizes)");
  }
  const MultilevelFitOptions fit =
    TransferFitOptions(options.Levels, options.InitialSpans, options.Smoothing);
  DetailMixResult result;
  result.TargetBase = FitMultilevelBSpline(targetUV, target, {}, fit).Lattice;
  const DetailExtractionResult own = ExtractDetail(result.TargetBase, targetUV, target, {}, {});
  result.UV = own.UV;
  if (progress)
  {
    progress(0.3);
  }
  const SourceDetail a = DetailOf(first, firstUV, fit);
  const SourceDetail b = DetailOf(second, secondUV, fit);
  if (progress)
  {
    progress(0.7);
  }
  result.FirstScale =
    options.FirstScale > 0.0 ? options.FirstScale : AutomaticDetailScale(result.TargetBase, a.Base);
  result.SecondScale = options.SecondScale > 0.0 ? options.SecondScale
                                                 : AutomaticDetailScale(result.TargetBase, b.Base);

  const std::size_t n = target.size();
  result.FirstDetail.resize(n);
  result.SecondDetail.resize(n);
  result.Detail.resize(n);
  const ParameterDomainInterpolator readFirst(a.Detail.UV);
  const ParameterDomainInterpolator readSecond(b.Detail.UV);
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      result.FirstDetail[i] =
        result.FirstScale * readFirst.Interpolate(a.Detail.Detail, result.UV[i]);
      result.SecondDetail[i] =
        result.SecondScale * readSecond.Interpolate(b.Detail.Detail, result.UV[i]);
      result.Detail[i] =
        options.Weight * result.FirstDetail[i] + (1.0 - options.Weight) * result.SecondDetail[i];
    }
  });
  const Points3 noNormals;
  const DetailMapping mapping(result.UV, result.Detail, noNormals);
  mapping.Map(result.TargetBase, 1.0, result.Points, &result.Normals);
  if (progress)
  {
    progress(1.0);
  }
  return result;
}

} // namespace pointdetail
