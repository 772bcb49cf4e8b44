#include "DetailTransfer.h"

#include "DetailExtraction.h"
#include "DetailMapping.h"
#include "Error.h"
#include "MultilevelBSplineFit.h"
#include "Parallel.h"
#include "ParameterDomainInterpolator.h"
#include "ParameterWarp.h"
#include "TransferSupport.h"

#include <cmath>
#include <string>

namespace pointdetail
{

DetailTransferResult TransferDetail(const Points3& source, const Points2& sourceUV,
  const Points3& sourceNormals, const Points3& target, const Points2& targetUV,
  const DetailTransferOptions& options, const ProgressFunction& progress)
{
  CheckTransferPatch("source", source, sourceUV);
  CheckTransferPatch("target", target, targetUV);
  if (!sourceNormals.empty() && sourceNormals.size() != source.size())
  {
    throw Error("the source patch has " + std::to_string(source.size()) + " points but " +
      std::to_string(sourceNormals.size()) + " normals");
  }
  if (!(options.Scale >= 0.0) || !std::isfinite(options.Scale))
  {
    throw Error(
      "the detail scale must be positive (or 0 to choose it from the base surfaces' sizes)");
  }
  const MultilevelFitOptions fit =
    TransferFitOptions(options.Levels, options.InitialSpans, options.Smoothing);
  auto step = [&](double begin, double end) -> ProgressFunction {
    if (!progress)
    {
      return nullptr;
    }
    return [&progress, begin, end](double f) { progress(begin + (end - begin) * f); };
  };

  DetailTransferResult result;
  // the two base surfaces and the source's detail over its own
  result.SourceBase = FitMultilevelBSpline(sourceUV, source, {}, fit, step(0.0, 0.3)).Lattice;
  result.TargetBase = FitMultilevelBSpline(targetUV, target, {}, fit, step(0.3, 0.6)).Lattice;
  const DetailExtractionResult detail =
    ExtractDetail(result.SourceBase, sourceUV, source, sourceNormals, {}, step(0.6, 0.8));
  result.UV = detail.UV;
  result.SourceDetail = detail.Detail;
  // the feature warp moves where the detail lands. The detail being a height over M~ at its
  // foot point, this is what fitting M~ over the warped parameters gives, without asking a
  // coarse base surface to follow the warp (which it cannot: its foot points would slide back).
  Points2 sourceFeatures = options.SourceFeatures;
  if (!options.SourceFeaturePoints.empty())
  {
    sourceFeatures.clear();
    for (Index k : options.SourceFeaturePoints)
    {
      if (k < 0 || static_cast<std::size_t>(k) >= result.UV.size())
      {
        throw Error(
          "source feature point " + std::to_string(k) + " is not a point of the source patch");
      }
      sourceFeatures.push_back(result.UV[static_cast<std::size_t>(k)]);
    }
  }
  if (!sourceFeatures.empty() || !options.TargetFeatures.empty())
  {
    const ParameterWarp warp(sourceFeatures, options.TargetFeatures);
    result.SmallestWarpJacobian = warp.SmallestJacobian();
    ParallelFor(0, result.UV.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        result.UV[i] = warp(result.UV[i]);
      }
    });
  }
  result.Scale = options.Scale > 0.0 ? options.Scale
                                     : AutomaticDetailScale(result.TargetBase, result.SourceBase);

  // the detail to place: the source's, scaled, blended across the belt into the target's own
  const std::size_t n = source.size();
  Points3& placed = result.Detail;
  placed.resize(n);
  result.BlendWeight.assign(n, 1.0);
  result.TargetDetail.assign(n, Vector3::Zero());
  if (options.Belt)
  {
    const DetailExtractionResult own = ExtractDetail(result.TargetBase, targetUV, target, {}, {});
    const ParameterDomainInterpolator interpolator(own.UV);
    ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        result.BlendWeight[i] = (*options.Belt)(result.UV[i]);
        result.TargetDetail[i] = interpolator.Interpolate(own.Detail, result.UV[i]);
      }
    });
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const double f = result.BlendWeight[i];
    placed[i] = (1.0 - f) * result.TargetDetail[i] + f * result.Scale * result.SourceDetail[i];
  }
  if (progress)
  {
    progress(0.9);
  }
  // the source's normal coefficients stay valid for a scaled detail up to the scale's effect on
  // the tangential parts, which the foot-point projection keeps near zero
  const DetailMapping mapping(result.UV, placed, detail.NormalCoefficients);
  mapping.Map(result.TargetBase, 1.0, result.Points, &result.Normals);
  if (progress)
  {
    progress(1.0);
  }
  return result;
}

} // namespace pointdetail
