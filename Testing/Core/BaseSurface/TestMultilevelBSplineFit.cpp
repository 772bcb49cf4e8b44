#include "MultilevelBSplineFit.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pointdetail;

TEST(MultilevelBSplineFit, ResidualFallsWithEveryLevel)
{
  const auto patch =
    synthetic::MakeBumpyGrid(60, { { 0.3, 0.4, 0.2, 0.05 }, { 0.7, 0.6, 0.1, -0.03 } });
  MultilevelFitOptions options;
  options.NumberOfLevels = 6;
  options.InitialSpansU = options.InitialSpansV = 1;
  const auto fit = FitMultilevelBSpline(patch.UV, patch.Points, {}, options);
  ASSERT_EQ(fit.LevelResiduals.size(), 6u);
  for (std::size_t k = 1; k < fit.LevelResiduals.size(); ++k)
  {
    EXPECT_LT(fit.LevelResiduals[k], fit.LevelResiduals[k - 1]) << "level " << k;
  }
  EXPECT_LT(fit.LevelResiduals.back(), 0.1 * fit.LevelResiduals.front());
  // the combined lattice is the surface whose residuals were reported
  double sum2 = 0.0;
  for (std::size_t i = 0; i < patch.Points.size(); ++i)
  {
    sum2 +=
      (fit.Lattice.Evaluate(patch.UV[i].x(), patch.UV[i].y()) - patch.Points[i]).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(sum2 / patch.Points.size()), fit.LevelResiduals.back(), 1e-12);
}

TEST(MultilevelBSplineFit, ReproducesAPlaneExactly)
{
  // a tilted plane, with parameters that are a non-linear function of the position
  std::mt19937 random(3);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  const Vector3 origin(0.3, -2.0, 1.0), a(1.0, 0.5, 0.2), b(-0.3, 1.0, 0.7);
  const Vector3 normal = a.cross(b).normalized();
  Points2 uv;
  Points3 xyz;
  for (int i = 0; i < 3000; ++i)
  {
    const double u = value(random), v = value(random);
    uv.emplace_back(u, v);
    xyz.push_back(origin + (u + 0.2 * u * v) * a + (v * v) * b);
  }
  MultilevelFitOptions options;
  options.NumberOfLevels = 5;
  // every control point on the plane, by either kind of level (the least-squares levels solve
  // for border control points that few points reach, which lifts the rounding of the points'
  // coordinates to a few 1e-12)
  for (LevelFit method : { LevelFit::LeastSquares, LevelFit::Approximation })
  {
    options.Method = method;
    const auto fit = FitMultilevelBSpline(uv, xyz, {}, options);
    for (const auto& p : fit.Lattice.Points())
    {
      EXPECT_LT(
        std::abs((p - origin).dot(normal)), method == LevelFit::LeastSquares ? 1e-11 : 1e-12);
    }
  }
  options.Method = LevelFit::Automatic;
  // an affine parameterization is reproduced exactly, not only the plane
  Points3 affine;
  for (const auto& q : uv)
  {
    affine.push_back(origin + q.x() * a + q.y() * b);
  }
  const auto exact = FitMultilevelBSpline(uv, affine, {}, options);
  for (std::size_t i = 0; i < uv.size(); ++i)
  {
    EXPECT_LT((exact.Lattice.Evaluate(uv[i].x(), uv[i].y()) - affine[i]).norm(), 1e-12);
  }
}

TEST(MultilevelBSplineFit, FitsASubsetAndKeepsLevels)
{
  const auto patch = synthetic::MakeBumpyGrid(40, { { 0.5, 0.5, 0.3, 0.1 } });
  IndexList subset;
  for (Index i = 0; i < static_cast<Index>(patch.Points.size()); i += 3)
  {
    subset.push_back(i);
  }
  MultilevelFitOptions options;
  options.NumberOfLevels = 4;
  options.KeepLevels = true;
  const auto fit = FitMultilevelBSpline(patch.UV, patch.Points, subset, options);
  ASSERT_EQ(fit.CumulativeLevels.size(), 4u);
  for (const auto& level : fit.CumulativeLevels)
  {
    EXPECT_TRUE(level.SameShape(fit.Lattice));
  }
  for (std::size_t c = 0; c < fit.Lattice.Size(); ++c)
  {
    EXPECT_EQ(fit.CumulativeLevels.back().Points()[c], fit.Lattice.Points()[c]);
  }
}

TEST(MultilevelBSplineFit, ASubsetIsFittedAsIfItWereAllThePoints)
{
  // the points left out are far off the surface: fitting the subset must not see them
  auto patch = synthetic::MakeBumpyGrid(40, { { 0.5, 0.5, 0.3, 0.1 } });
  IndexList subset;
  Points2 subsetUV;
  Points3 subsetPoints;
  for (Index i = 0; i < static_cast<Index>(patch.Points.size()); ++i)
  {
    if (i % 3 == 0)
    {
      subset.push_back(i);
      subsetUV.push_back(patch.UV[static_cast<std::size_t>(i)]);
      subsetPoints.push_back(patch.Points[static_cast<std::size_t>(i)]);
    }
    else
    {
      patch.Points[static_cast<std::size_t>(i)].z() += 5.0;
    }
  }
  MultilevelFitOptions options;
  options.NumberOfLevels = 4;
  const auto ofSubset = FitMultilevelBSpline(patch.UV, patch.Points, subset, options);
  const auto alone = FitMultilevelBSpline(subsetUV, subsetPoints, {}, options);
  ASSERT_TRUE(ofSubset.Lattice.SameShape(alone.Lattice));
  for (std::size_t c = 0; c < alone.Lattice.Size(); ++c)
  {
    EXPECT_LT((ofSubset.Lattice.Points()[c] - alone.Lattice.Points()[c]).norm(), 1e-9) << c;
  }
}

TEST(MultilevelBSplineFit, FitsADomainOfUnequalSides)
{
  // u over [-1, 3], v over [10, 10.5]: a smooth function of both is approximated everywhere
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(-1.0, 3.0), v(10.0, 10.5);
  auto height = [](double a, double b) { return std::sin(a) * std::cos(6.0 * (b - 10.0)); };
  Points2 uv;
  Points3 xyz;
  for (int i = 0; i < 6000; ++i)
  {
    uv.emplace_back(u(random), v(random));
    xyz.emplace_back(uv.back().x(), uv.back().y(), height(uv.back().x(), uv.back().y()));
  }
  MultilevelFitOptions options;
  options.NumberOfLevels = 5;
  options.Bounds = { -1.0, 3.0, 10.0, 10.5 };
  const auto fit = FitMultilevelBSpline(uv, xyz, {}, options);
  double largest = 0.0, squares = 0.0;
  for (std::size_t i = 0; i < uv.size(); ++i)
  {
    const double off = (fit.Lattice.Evaluate(uv[i].x(), uv[i].y()) - xyz[i]).norm();
    largest = std::max(largest, off);
    squares += off * off;
  }
  // (the heights span [-1, 1]; a v clamped into the u range would be off by about 1)
  EXPECT_LT(std::sqrt(squares / static_cast<double>(uv.size())), 0.005);
  EXPECT_LT(largest, 0.05);
}

TEST(MultilevelBSplineFit, RejectsBadInput)
{
  MultilevelFitOptions options;
  EXPECT_THROW(FitMultilevelBSpline({}, {}, {}, options), std::exception);
  EXPECT_THROW(FitMultilevelBSpline({ Vector2(0, 0) }, {}, {}, options), std::exception);
  options.NumberOfLevels = 0;
  EXPECT_THROW(
    FitMultilevelBSpline({ Vector2(0, 0) }, { Vector3(0, 0, 0) }, {}, options), std::exception);
  options.NumberOfLevels = 16;
  EXPECT_THROW(
    FitMultilevelBSpline({ Vector2(0, 0) }, { Vector3(0, 0, 0) }, {}, options), std::exception);
}
