#include "Error.h"
#include "ParameterWarp.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <random>

using namespace pointdetail;

namespace
{
// the Jacobian determinant of the warp by central differences of the warp itself
double FiniteDifferenceJacobian(const ParameterWarp& warp, const Vector2& x)
{
  const double h = 1e-6;
  Eigen::Matrix2d jacobian;
  jacobian.col(0) = (warp(x + Vector2(h, 0)) - warp(x - Vector2(h, 0))) / (2 * h);
  jacobian.col(1) = (warp(x + Vector2(0, h)) - warp(x - Vector2(0, h))) / (2 * h);
  return jacobian.determinant();
}
} // namespace

TEST(ParameterWarp, PairsCoincideAndTheWarpIsOneToOne)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> where(0.15, 0.85), shift(-0.06, 0.06);
  Points2 from, to;
  for (int k = 0; k < 6; ++k)
  {
    from.emplace_back(where(random), where(random));
    to.push_back(from.back() + Vector2(shift(random), shift(random)));
  }
  const ParameterWarp warp(from, to);
  for (std::size_t k = 0; k < from.size(); ++k)
  {
    EXPECT_LT((warp(from[k]) - to[k]).norm(), 1e-9);
  }
  EXPECT_GT(warp.SmallestJacobian(), 0.0);
  // the border stays, and a fine grid's triangles keep their orientation
  EXPECT_LT((warp(Vector2(0.0, 0.37)) - Vector2(0.0, 0.37)).norm(), 1e-15);
  EXPECT_LT((warp(Vector2(0.81, 1.0)) - Vector2(0.81, 1.0)).norm(), 1e-15);
  // and so is what lies outside (foot points may leave the square by a little)
  for (const Vector2 outside : { Vector2(1.03, 0.5), Vector2(0.4, -0.02), Vector2(-0.1, 1.1) })
  {
    EXPECT_EQ(warp(outside), outside);
  }
  const int n = 120;
  auto cross = [](const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const Vector2 a = warp(Vector2(double(i) / n, double(j) / n));
      const Vector2 b = warp(Vector2(double(i + 1) / n, double(j) / n));
      const Vector2 c = warp(Vector2(double(i) / n, double(j + 1) / n));
      ASSERT_GT(cross(b - a, c - a), 0.0) << i << " " << j;
    }
  }
}

TEST(ParameterWarp, ImpossibleOrBadPairsAreRefused)
{
  // two pairs that cross each other over a long way fold the domain
  EXPECT_THROW(ParameterWarp({ Vector2(0.3, 0.5), Vector2(0.7, 0.5) },
                 { Vector2(0.7, 0.5), Vector2(0.3, 0.5) }),
    std::exception);
  EXPECT_THROW(ParameterWarp({ Vector2(0.3, 0.5) }, {}), std::exception); // counts
  EXPECT_THROW(
    ParameterWarp({ Vector2(1.3, 0.5) }, { Vector2(0.5, 0.5) }), std::exception); // outside
  EXPECT_THROW(ParameterWarp({ Vector2(0.3, 0.5), Vector2(0.3, 0.5) },
                 { Vector2(0.4, 0.5), Vector2(0.2, 0.5) }),
    std::exception); // one source feature sent two ways
}

TEST(ParameterWarp, ItsJacobianIsThatOfTheWarp)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> inside(0.2, 0.8), nudge(-0.06, 0.06);
  int warps = 0;
  for (int trial = 0; trial < 20; ++trial)
  {
    Points2 source, target;
    for (int k = 0; k < 3; ++k)
    {
      source.emplace_back(inside(random), inside(random));
      target.push_back(source.back() + Vector2(nudge(random), nudge(random)));
    }
    try
    {
      const ParameterWarp warp(source, target);
      ++warps;
      for (const auto& p : source)
      {
        EXPECT_LT((warp(p) - target[static_cast<std::size_t>(&p - source.data())]).norm(), 1e-9);
      }
      for (int j = 1; j < 10; ++j)
      {
        for (int i = 1; i < 10; ++i)
        {
          const Vector2 x(0.1 * i, 0.1 * j);
          EXPECT_NEAR(warp.Jacobian(x), FiniteDifferenceJacobian(warp, x), 1e-6)
            << "trial " << trial << " at " << x.transpose();
        }
      }
      EXPECT_GT(warp.SmallestJacobian(), 0.0);
    }
    catch (const Error&)
    {
      // (a set of pairs that would fold the domain: refused, as it must be)
    }
  }
  EXPECT_GE(warps, 10); // most small nudges make a warp
}
