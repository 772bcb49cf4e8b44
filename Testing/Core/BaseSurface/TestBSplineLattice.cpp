#include "BSplineLattice.h"
#include "CubicBSpline.h"

#include <gtest/gtest.h>

#include <random>

using namespace pointdetail;

namespace
{
BSplineLattice RandomLattice(int m, int n, unsigned seed)
{
  BSplineLattice lattice(m, n, { -1.0, 2.0, 0.5, 1.5 });
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (auto& p : lattice.Points())
  {
    p = Vector3(value(random), value(random), value(random));
  }
  return lattice;
}
} // namespace

TEST(CubicBSpline, PartitionOfUnityAndDerivatives)
{
  for (double t = 0.0; t <= 1.0; t += 0.05)
  {
    double b[4], d[4], bp[4], bm[4];
    CubicBSpline::Values(t, b);
    CubicBSpline::Derivatives(t, d);
    EXPECT_NEAR(b[0] + b[1] + b[2] + b[3], 1.0, 1e-15);
    EXPECT_NEAR(d[0] + d[1] + d[2] + d[3], 0.0, 1e-15);
    const double e = 1e-6;
    CubicBSpline::Values(t + e, bp);
    CubicBSpline::Values(t - e, bm);
    for (int k = 0; k < 4; ++k)
    {
      EXPECT_GT(b[k], -1e-15);
      EXPECT_NEAR(d[k], (bp[k] - bm[k]) / (2 * e), 1e-8);
    }
  }
}

TEST(BSplineLattice, DerivativesMatchFiniteDifferences)
{
  const BSplineLattice lattice = RandomLattice(5, 3, 1);
  const double e = 1e-6;
  for (double u : { -1.0, -0.3, 0.4, 1.99 })
  {
    for (double v : { 0.5, 0.77, 1.2, 1.5 })
    {
      const SurfaceSample s = lattice.Sample(u, v);
      EXPECT_LT((s.Position - lattice.Evaluate(u, v)).norm(), 1e-14);
      const Vector3 du = (lattice.Evaluate(u + e, v) - lattice.Evaluate(u - e, v)) / (2 * e);
      const Vector3 dv = (lattice.Evaluate(u, v + e) - lattice.Evaluate(u, v - e)) / (2 * e);
      EXPECT_LT((s.Du - du).norm(), 1e-7);
      EXPECT_LT((s.Dv - dv).norm(), 1e-7);
    }
  }
}

TEST(BSplineLattice, WeightsReproduceEvaluation)
{
  const BSplineLattice lattice = RandomLattice(4, 6, 2);
  std::array<int, 16> indices;
  std::array<double, 16> weights;
  lattice.Weights(0.3, 1.1, indices, weights);
  Vector3 sum = Vector3::Zero();
  double total = 0.0;
  for (int k = 0; k < 16; ++k)
  {
    sum += weights[k] * lattice.Points()[indices[k]];
    total += weights[k];
  }
  EXPECT_NEAR(total, 1.0, 1e-14);
  EXPECT_LT((sum - lattice.Evaluate(0.3, 1.1)).norm(), 1e-14);
}

TEST(BSplineLattice, RefinementKeepsTheSurface)
{
  const BSplineLattice coarse = RandomLattice(3, 2, 3);
  const BSplineLattice fine = coarse.Refined();
  ASSERT_EQ(fine.SpansU(), 6);
  ASSERT_EQ(fine.SpansV(), 4);
  for (double u = -1.0; u <= 2.0; u += 0.137)
  {
    for (double v = 0.5; v <= 1.5; v += 0.071)
    {
      EXPECT_LT((coarse.Evaluate(u, v) - fine.Evaluate(u, v)).norm(), 1e-13) << u << " " << v;
      const SurfaceSample a = coarse.Sample(u, v);
      const SurfaceSample b = fine.Sample(u, v);
      EXPECT_LT((a.Du - b.Du).norm(), 1e-12);
      EXPECT_LT((a.Dv - b.Dv).norm(), 1e-12);
    }
  }
}

TEST(BSplineLattice, ReproducesAffineMaps)
{
  // control point (i, j) at parameter (umin + (i-1) hu, vmin + (j-1) hv) for a linear map
  BSplineLattice lattice(4, 4, { 0.0, 2.0, 0.0, 1.0 });
  const Vector3 origin(1, 2, 3), a(0.5, -1, 2), b(-2, 0.25, 1);
  for (int j = 0; j < lattice.SizeV(); ++j)
  {
    for (int i = 0; i < lattice.SizeU(); ++i)
    {
      lattice(i, j) =
        origin + (i - 1) * lattice.SpanWidthU() * a + (j - 1) * lattice.SpanWidthV() * b;
    }
  }
  for (double u = 0.0; u <= 2.0; u += 0.1)
  {
    for (double v = 0.0; v <= 1.0; v += 0.1)
    {
      EXPECT_LT((lattice.Evaluate(u, v) - (origin + u * a + v * b)).norm(), 1e-13);
    }
  }
}

TEST(BSplineLattice, RejectsInvalidShapes)
{
  EXPECT_THROW(BSplineLattice(0, 3, { 0, 1, 0, 1 }), std::exception);
  BSplineLattice lattice(2, 2, { 0, 1, 0, 1 });
  EXPECT_TRUE(lattice.IsValid());
  lattice.Points()[3].x() = std::nan("");
  EXPECT_FALSE(lattice.IsValid());
  EXPECT_FALSE(BSplineLattice(2, 2, { 0, 0, 0, 1 }).IsValid());
}
