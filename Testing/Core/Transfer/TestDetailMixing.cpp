#include "DetailMixing.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

using namespace pointdetail;

namespace
{
const synthetic::Bump First{ 0.3, 0.3, 0.08, 0.01 };
const synthetic::Bump Second{ 0.7, 0.65, 0.08, 0.02 };

// the largest height of the result near a point of the domain
double HeightNear(const DetailMixResult& mixed, const Vector2& where)
{
  double best = -1.0;
  for (std::size_t i = 0; i < mixed.Points.size(); ++i)
  {
    if ((mixed.UV[i] - where).norm() < 0.02)
    {
      best = std::max(best, mixed.Detail[i].z());
    }
  }
  return best;
}
} // namespace

TEST(DetailMixing, TheWeightSharesOutTheTwoDetails)
{
  const auto a = synthetic::MakeBumpyGrid(90, { First }, 0.3, 1);
  const auto b = synthetic::MakeBumpyGrid(70, { Second }, 0.3, 2);
  const auto target = synthetic::MakeBumpyGrid(80, {}, 0.3, 3);
  DetailMixOptions options;
  options.Levels = 1; // 2 spans: the bumps are detail
  options.FirstScale = options.SecondScale = 1.0;
  for (double alpha : { 0.0, 0.25, 1.0 })
  {
    options.Weight = alpha;
    const auto mixed =
      MixDetails(target.Points, target.UV, a.Points, a.UV, b.Points, b.UV, options);
    ASSERT_EQ(mixed.Points.size(), target.Points.size());
    // each bump at its place, at its share of the height (the coarse base takes a little of it)
    EXPECT_NEAR(
      HeightNear(mixed, Vector2(First.X, First.Y)), alpha * First.Height, 0.15 * First.Height)
      << alpha;
    EXPECT_NEAR(HeightNear(mixed, Vector2(Second.X, Second.Y)), (1 - alpha) * Second.Height,
      0.15 * Second.Height)
      << alpha;
    // the detail placed is the weighted sum, exactly
    for (std::size_t i = 0; i < mixed.Points.size(); ++i)
    {
      ASSERT_LT(
        (mixed.Detail[i] - (alpha * mixed.FirstDetail[i] + (1 - alpha) * mixed.SecondDetail[i]))
          .norm(),
        1e-15);
    }
  }
}

TEST(DetailMixing, TheMixedDetailSitsOnTheTargetsBase)
{
  // the target 2 above the sources: its points carry the mixed heights over its own base
  const auto a = synthetic::MakeBumpyGrid(90, { First }, 0.3, 1);
  const auto b = synthetic::MakeBumpyGrid(70, { Second }, 0.3, 2);
  auto target = synthetic::MakeBumpyGrid(80, {}, 0.3, 3);
  for (auto& p : target.Points)
  {
    p.z() += 2.0;
  }
  DetailMixOptions options;
  options.Levels = 1;
  options.FirstScale = options.SecondScale = 1.0;
  options.Weight = 0.4;
  const auto mixed = MixDetails(target.Points, target.UV, a.Points, a.UV, b.Points, b.UV, options);
  double worst = 0.0;
  for (std::size_t i = 0; i < mixed.Points.size(); ++i)
  {
    // (a flat base: its normal is +z, the height t goes straight up)
    worst = std::max(worst, std::abs(mixed.Points[i].z() - (2.0 + mixed.Detail[i].z())));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(DetailMixing, BadInputIsRefused)
{
  const auto a = synthetic::MakeBumpyGrid(20, { First });
  DetailMixOptions options;
  options.Weight = 1.5;
  EXPECT_THROW(MixDetails(a.Points, a.UV, a.Points, a.UV, a.Points, a.UV, options), std::exception);
  options.Weight = 0.5;
  EXPECT_THROW(MixDetails(a.Points, a.UV, a.Points, {}, a.Points, a.UV, options), std::exception);
}
