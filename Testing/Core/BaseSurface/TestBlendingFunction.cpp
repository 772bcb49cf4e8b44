#include "BlendingFunction.h"
#include "ParameterDomainInterpolator.h"

#include <gtest/gtest.h>

#include <random>

using namespace pointdetail;

TEST(BlendingFunction, IsOneInsideZeroOutsideAndC1)
{
  const auto f = BlendingFunction::Rectangle({ 0.3, 0.6, 0.4, 0.5 }, { 0.1, 0.8, 0.2, 0.9 });
  EXPECT_EQ(f(Vector2(0.45, 0.45)), 1.0);
  EXPECT_EQ(f(Vector2(0.05, 0.45)), 0.0);
  EXPECT_EQ(f(Vector2(0.45, 0.95)), 0.0);
  // value and derivative continuous across the belt's edges: compare one-sided slopes
  const double e = 1e-7;
  for (double x : { 0.1, 0.3, 0.6, 0.8 })
  {
    const double left = (f(Vector2(x, 0.45)) - f(Vector2(x - e, 0.45))) / e;
    const double right = (f(Vector2(x + e, 0.45)) - f(Vector2(x, 0.45))) / e;
    EXPECT_NEAR(left, right, 1e-5) << x;
    EXPECT_NEAR(left, 0.0, 1e-5) << x; // h'(0) = h'(1) = 0
  }
  // monotone across the belt
  double previous = 0.0;
  for (double x = 0.1; x <= 0.3; x += 0.01)
  {
    const double value = f(Vector2(x, 0.45));
    EXPECT_GE(value, previous - 1e-15);
    previous = value;
  }
  EXPECT_NEAR(f(Vector2(0.2, 0.45)), 0.5, 1e-12); // h(1/2) = 1/2
}

TEST(BlendingFunction, ARectangleOfUnequalSidesBlendsEachSideByItsOwnBounds)
{
  // effective [0.2, 0.8] x [0.45, 0.55], filter [0.1, 0.9] x [0.3, 0.7]: every bound different
  const auto w = BlendingFunction::Rectangle({ 0.2, 0.8, 0.45, 0.55 }, { 0.1, 0.9, 0.3, 0.7 });
  EXPECT_EQ(w(Vector2(0.5, 0.5)), 1.0);
  EXPECT_EQ(w(Vector2(0.5, 0.46)), 1.0);
  EXPECT_EQ(w(Vector2(0.5, 0.25)), 0.0); // below the filter in v, above it in u
  EXPECT_EQ(w(Vector2(0.5, 0.75)), 0.0);
  EXPECT_EQ(w(Vector2(0.05, 0.5)), 0.0);
  EXPECT_EQ(w(Vector2(0.95, 0.5)), 0.0);
  // across each side's own belt, the profile in its own coordinate: the middle of the belt
  // halfway
  for (const auto& [at, side] :
    { std::pair{ Vector2(0.15, 0.5), "umin" }, std::pair{ Vector2(0.85, 0.5), "umax" },
      std::pair{ Vector2(0.5, 0.375), "vmin" }, std::pair{ Vector2(0.5, 0.625), "vmax" } })
  {
    EXPECT_NEAR(w(at), 0.5, 1e-12) << side;
  }
}

TEST(BlendingFunction, DiskBlendsByDistance)
{
  const auto f = BlendingFunction::Disk(Vector2(0.5, 0.5), 0.1, 0.3);
  EXPECT_EQ(f(Vector2(0.55, 0.5)), 1.0);
  EXPECT_NEAR(f(Vector2(0.7, 0.5)), 0.5, 1e-12);
  EXPECT_EQ(f(Vector2(0.5, 0.85)), 0.0);
}

TEST(BlendingFunction, RejectsRegionsWithoutABelt)
{
  EXPECT_THROW(
    BlendingFunction::Rectangle({ 0.3, 0.6, 0.3, 0.6 }, { 0.3, 0.8, 0.2, 0.9 }), std::exception);
  EXPECT_THROW(
    BlendingFunction::Rectangle({ 0.6, 0.3, 0.3, 0.6 }, { 0.1, 0.8, 0.2, 0.9 }), std::exception);
  EXPECT_THROW(BlendingFunction::Disk(Vector2(0.5, 0.5), 0.3, 0.3), std::exception);
  EXPECT_THROW(BlendingFunction::Disk(Vector2(0.5, std::nan("")), 0.1, 0.3), std::exception);
}

TEST(ParameterDomainInterpolator, ReproducesLinearFields)
{
  std::mt19937 random(2);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  Points2 uv;
  Points3 field;
  for (int i = 0; i < 500; ++i)
  {
    uv.emplace_back(value(random), value(random));
    field.emplace_back(2 * uv.back().x() - uv.back().y(), 1.0, 0.5 * uv.back().y());
  }
  // the corners, so that the whole square is inside the hull
  for (const Vector2 c : { Vector2(0, 0), Vector2(1, 0), Vector2(1, 1), Vector2(0, 1) })
  {
    uv.push_back(c);
    field.emplace_back(2 * c.x() - c.y(), 1.0, 0.5 * c.y());
  }
  const ParameterDomainInterpolator interpolator(uv);
  for (int i = 0; i < 200; ++i)
  {
    const Vector2 q(value(random), value(random));
    const Vector3 expected(2 * q.x() - q.y(), 1.0, 0.5 * q.y());
    EXPECT_LT((interpolator.Interpolate(field, q) - expected).norm(), 1e-12);
  }
  // outside the hull: the nearest site's value
  const Vector3 outside = interpolator.Interpolate(field, Vector2(2.0, 2.0));
  EXPECT_LT((outside - Vector3(1.0, 1.0, 0.5)).norm(), 1e-12);
}
