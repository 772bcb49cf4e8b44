#include "DetailBlending.h"

#include "Error.h"

#include <gtest/gtest.h>

#include <random>

using namespace pointdetail;

namespace
{

// a source whose detail is linear in the parameters (interpolation over its triangles then
// reproduces it exactly), on a jittered grid over the unit square
struct LinearSource
{
  Points2 UV;
  Points3 Detail;
  Points3 Normal;
  static Vector3 DetailAt(const Vector2& p)
  {
    return Vector3(0.1 * p.x(), -0.2 * p.y(), 0.3 + 0.5 * p.x() - p.y());
  }
  static Vector3 NormalAt(const Vector2& p) { return Vector3(p.x(), p.y(), 1.0); }
  LinearSource()
  {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.02, 0.02);
    for (int i = 0; i <= 20; ++i)
    {
      for (int j = 0; j <= 20; ++j)
      {
        const bool side = i == 0 || j == 0 || i == 20 || j == 20;
        const Vector2 p(
          i / 20.0 + (side ? 0.0 : jitter(random)), j / 20.0 + (side ? 0.0 : jitter(random)));
        this->UV.push_back(p);
        this->Detail.push_back(DetailAt(p));
        this->Normal.push_back(NormalAt(p));
      }
    }
  }
};

} // namespace

// Outside the filter region the target keeps its own detail, inside the effective region it
// takes the source's interpolated detail times the scale, and across the belt the two mix by
// the blending function's weight, which the result reports.
TEST(DetailBlending, KeepsTheTargetOutsideTakesTheSourceInsideAndMixesByTheWeightBetween)
{
  const LinearSource source;
  const auto belt = BlendingFunction::Rectangle({ 0.4, 0.6, 0.4, 0.6 }, { 0.2, 0.8, 0.2, 0.8 });
  const Points2 targetUV = { { 0.5, 0.5 }, { 0.1, 0.5 }, { 0.3, 0.5 }, { 0.5, 0.75 },
    { 0.95, 0.05 } };
  Points3 targetDetail, targetNormal;
  for (std::size_t i = 0; i < targetUV.size(); ++i)
  {
    targetDetail.emplace_back(0.0, 0.0, -1.0 - double(i));
    targetNormal.emplace_back(0.0, 1.0, 0.0);
  }
  const double scale = 1.5;
  const DetailBlendResult r = BlendDetail(
    belt, targetUV, targetDetail, targetNormal, source.UV, source.Detail, source.Normal, scale);
  ASSERT_EQ(r.Detail.size(), targetUV.size());
  ASSERT_EQ(r.Normal.size(), targetUV.size());
  for (std::size_t i = 0; i < targetUV.size(); ++i)
  {
    const double f = belt(targetUV[i]);
    EXPECT_DOUBLE_EQ(r.Weight[i], f) << i;
    const Vector3 expected =
      (1.0 - f) * targetDetail[i] + f * scale * LinearSource::DetailAt(targetUV[i]);
    EXPECT_LT((r.Detail[i] - expected).norm(), 1e-12) << i;
    const Vector3 normal = (1.0 - f) * targetNormal[i] + f * LinearSource::NormalAt(targetUV[i]);
    EXPECT_LT((r.Normal[i] - normal).norm(), 1e-12) << i;
  }
  EXPECT_EQ(r.Weight[0], 1.0);
  EXPECT_EQ(r.Weight[1], 0.0);
  EXPECT_GT(r.Weight[2], 0.0);
  EXPECT_LT(r.Weight[2], 1.0);
  EXPECT_EQ(r.Detail[1], targetDetail[1]); // untouched, not recomputed
  EXPECT_EQ(r.Detail[4], targetDetail[4]);
}

TEST(DetailBlending, WithoutNormalsGivesNoneAndMismatchedSizesAreAnError)
{
  const LinearSource source;
  const auto belt = BlendingFunction::Disk(Vector2(0.5, 0.5), 0.1, 0.3);
  const Points2 targetUV = { { 0.5, 0.5 }, { 0.9, 0.9 } };
  const Points3 targetDetail = { { 0.0, 0.0, 1.0 }, { 0.0, 0.0, 2.0 } };
  const DetailBlendResult r =
    BlendDetail(belt, targetUV, targetDetail, {}, source.UV, source.Detail, {}, 1.0);
  EXPECT_TRUE(r.Normal.empty());
  EXPECT_LT((r.Detail[0] - LinearSource::DetailAt(targetUV[0])).norm(), 1e-12);
  EXPECT_EQ(r.Detail[1], targetDetail[1]);
  EXPECT_THROW(
    BlendDetail(belt, targetUV, { targetDetail[0] }, {}, source.UV, source.Detail, {}, 1.0), Error);
  EXPECT_THROW(
    BlendDetail(belt, targetUV, targetDetail, {}, source.UV, source.Detail, source.Normal, 1.0),
    Error);
  EXPECT_THROW(BlendDetail(belt, targetUV, targetDetail, {}, {}, {}, {}, 1.0), Error);
}
