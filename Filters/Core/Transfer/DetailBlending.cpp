#include "DetailBlending.h"

#include "Error.h"
#include "Parallel.h"
#include "ParameterDomainInterpolator.h"

#include <array>

namespace pointdetail
{

DetailBlendResult BlendDetail(const BlendingFunction& blend, const Points2& targetUV,
  const Points3& targetDetail, const Points3& targetNormal, const Points2& sourceUV,
  const Points3& sourceDetail, const Points3& sourceNormal, double sourceScale)
{
  const std::size_t n = targetUV.size();
  const bool withNormals = !targetNormal.empty() || !sourceNormal.empty();
  if (targetDetail.size() != n || sourceDetail.size() != sourceUV.size() ||
    (withNormals && (targetNormal.size() != n || sourceNormal.size() != sourceUV.size())))
  {
    throw Error(
      "blending detail needs one detail (and detail normal, if any) per parameter on both sides");
  }
  const ParameterDomainInterpolator interpolator(sourceUV);
  DetailBlendResult result;
  result.Detail = targetDetail;
  result.Normal = targetNormal;
  result.Weight.assign(n, 0.0);
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      const double f = blend(targetUV[i]);
      result.Weight[i] = f;
      if (!(f > 0.0))
      {
        continue;
      }
      std::array<Index, 3> sites;
      std::array<double, 3> w;
      interpolator.Weights(targetUV[i], sites, w);
      Vector3 detail = Vector3::Zero(), normal = Vector3::Zero();
      for (int k = 0; k < 3; ++k)
      {
        const auto site = static_cast<std::size_t>(sites[static_cast<std::size_t>(k)]);
        detail += w[static_cast<std::size_t>(k)] * sourceDetail[site];
        if (withNormals)
        {
          normal += w[static_cast<std::size_t>(k)] * sourceNormal[site];
        }
      }
      result.Detail[i] = (1.0 - f) * targetDetail[i] + f * sourceScale * detail;
      if (withNormals)
      {
        result.Normal[i] = (1.0 - f) * targetNormal[i] + f * normal;
      }
    }
  });
  return result;
}

} // namespace pointdetail
