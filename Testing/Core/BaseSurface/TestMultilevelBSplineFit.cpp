#include "MultilevelBSplineFit.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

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
  const auto fit = FitMultilevelBSpline(uv, xyz, {}, options);
  for (const auto& p : fit.Lattice.Points())
  {
    EXPECT_LT(std::abs((p - origin).dot(normal)), 1e-12);
  }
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
