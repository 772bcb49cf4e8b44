// The least-squares level against the normal equations built point by point and solved densely,
// on every level the span moments are carried up to; and the faithful coarse levels it gives a
// multilevel fit of a sphere, where the paper's approximation sinks inside it.
#include "CubicBSpline.h"
#include "LeastSquaresLevel.h"
#include "MultilevelBSplineFit.h"
#include "SpanMoments.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>

using namespace pointdetail;

namespace
{
// The level's fit solved densely: (W^T W + R) G = W^T x + R prior, W the basis weights of each
// point, R the level's ridge (RidgeOfDiagonal of each diagonal, RidgeOfLargest of the largest)
Eigen::MatrixXd DenseFit(
  const Points2& uv, const Points3& values, const BSplineLattice& prior, double& residualSquares)
{
  const Eigen::Index m = static_cast<Eigen::Index>(prior.Size());
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(uv.size()), m);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(uv.size()), 3);
  for (std::size_t c = 0; c < uv.size(); ++c)
  {
    const LatticeSpan span = prior.Locate(uv[c].x(), uv[c].y());
    double bu[4], bv[4];
    CubicBSpline::Values(span.S, bu);
    CubicBSpline::Values(span.T, bv);
    for (int l = 0; l < 4; ++l)
      for (int k = 0; k < 4; ++k)
        w(static_cast<Eigen::Index>(c), (span.I + k) + (span.J + l) * prior.SizeU()) =
          bu[k] * bv[l];
    x.row(static_cast<Eigen::Index>(c)) = values[c].transpose();
  }
  Eigen::MatrixXd g0(m, 3);
  for (Eigen::Index k = 0; k < m; ++k)
    g0.row(k) = prior.Points()[static_cast<std::size_t>(k)].transpose();
  const Eigen::MatrixXd a = w.transpose() * w;
  const Eigen::VectorXd ridge =
    (RidgeOfDiagonal * a.diagonal()).array() + RidgeOfLargest * a.diagonal().maxCoeff();
  const Eigen::MatrixXd g = (a + Eigen::MatrixXd(ridge.asDiagonal()))
                              .ldlt()
                              .solve(w.transpose() * x + ridge.asDiagonal() * g0);
  residualSquares = (w * g - x).squaredNorm();
  return g;
}
} // namespace

TEST(LeastSquaresLevel, IsTheLeastSquaresFitAtEveryLevelTheMomentsReach)
{
  // 700 points, uneven (a denser corner, an empty strip), random values; the finest level 8 x 4
  // spans, the coarser ones from the moments carried up
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Points2 uv;
  Points3 values;
  while (uv.size() < 700)
  {
    const double u = std::pow(unit(random), 1.6), v = unit(random);
    if (v > 0.55 && v < 0.7)
      continue; // (no points here: those control points keep the prior's values)
    uv.emplace_back(u, v);
    values.emplace_back(std::sin(5 * u) + unit(random), v * v, 0.3 * unit(random));
  }
  uv.emplace_back(1.0, 1.0); // (on the domain's upper corner: the last span's far edge)
  values.emplace_back(0.5, 0.5, 0.5);
  const std::array<double, 4> bounds{ 0.0, 1.0, 0.0, 1.0 };
  SpanMoments moments(uv, values, 8, 4, bounds, ProcessGroup::Single());
  for (int level = 0; level < 3; ++level)
  {
    SCOPED_TRACE(
      "spans " + std::to_string(moments.SpansU()) + " x " + std::to_string(moments.SpansV()));
    BSplineLattice prior(moments.SpansU(), moments.SpansV(), bounds);
    for (std::size_t k = 0; k < prior.Size(); ++k)
      prior.Points()[k] = Vector3(std::cos(0.7 * k), 0.1 * k, -0.5);
    double squares = 0.0, expectedSquares = 0.0;
    const BSplineLattice fit = FitLevelLeastSquares(moments, prior, squares);
    const Eigen::MatrixXd expected = DenseFit(uv, values, prior, expectedSquares);
    double worst = 0.0;
    for (std::size_t k = 0; k < fit.Size(); ++k)
      worst = std::max(
        worst, (fit.Points()[k] - expected.row(static_cast<Eigen::Index>(k)).transpose()).norm());
    EXPECT_LT(worst, 1e-7 * expected.cwiseAbs().maxCoeff());
    EXPECT_NEAR(squares, expectedSquares, 1e-9 * (1.0 + expectedSquares));
    if (level < 2)
      moments = moments.Coarsened();
  }
}

TEST(LeastSquaresLevel, CoarseLevelsStandOnTheSurfaceTheyApproximate)
{
  // a square piece of the unit sphere (a cube's face projected, half-width 0.48), 36,100 points
  // evenly in its parameters; three levels from 2 x 2 spans: the least-squares levels stand on
  // the sphere, the paper's approximation stands inside it
  Points2 uv;
  Points3 xyz;
  const int n = 190;
  const double a = std::tan(0.48);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const double u = (i + 0.5) / n, v = (j + 0.5) / n;
      uv.emplace_back(u, v);
      xyz.push_back(Vector3(a * (2 * u - 1), a * (2 * v - 1), 1.0).normalized());
    }
  const auto p99 = [&](const MultilevelFitResult& fit) {
    std::vector<double> off;
    for (std::size_t c = 0; c < uv.size(); ++c)
      off.push_back(std::abs(fit.Lattice.Evaluate(uv[c].x(), uv[c].y()).norm() - 1.0));
    std::sort(off.begin(), off.end());
    return off[off.size() * 99 / 100];
  };
  MultilevelFitOptions options;
  options.NumberOfLevels = 3;
  options.Method = LevelFit::LeastSquares;
  const double faithful = p99(FitMultilevelBSpline(uv, xyz, {}, options));
  options.Method = LevelFit::Approximation;
  const double sunken = p99(FitMultilevelBSpline(uv, xyz, {}, options));
  EXPECT_LT(faithful, 0.002);
  EXPECT_GT(sunken, 2.5 * faithful) << "the approximation was expected to sink";
  options.Method = LevelFit::Automatic; // (a small lattice: the least-squares levels)
  EXPECT_EQ(p99(FitMultilevelBSpline(uv, xyz, {}, options)), faithful);
  // more spans than points (7 levels, 128 x 128 spans, a tenth of the points): the approximation
  IndexList tenth;
  for (Index c = 0; c < static_cast<Index>(uv.size()); c += 10)
    tenth.push_back(c);
  options.NumberOfLevels = 7;
  const auto automatic = FitMultilevelBSpline(uv, xyz, tenth, options);
  options.Method = LevelFit::Approximation;
  EXPECT_EQ(
    automatic.Lattice.Points(), FitMultilevelBSpline(uv, xyz, tenth, options).Lattice.Points());
}

TEST(LeastSquaresLevel, TheSamePointsInAnotherOrderGiveTheSameSurface)
{
  // a bumpy patch sampled unevenly (few points near two sides), fitted in its order and
  // reversed: the levels' sums are made in the order of the points' parameters, so the
  // lattices agree to rounding, not to the solve's amplification of it
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Points2 uv;
  Points3 xyz;
  for (int c = 0; c < 20000; ++c)
  {
    const double u = std::sqrt(unit(random)), v = std::pow(unit(random), 0.5);
    uv.emplace_back(u, v);
    xyz.emplace_back(u, v, 0.2 * std::sin(4 * u) * std::cos(3 * v) + 0.01 * unit(random));
  }
  MultilevelFitOptions options;
  options.NumberOfLevels = 6;
  options.Method = LevelFit::LeastSquares;
  const auto forward = FitMultilevelBSpline(uv, xyz, {}, options);
  std::reverse(uv.begin(), uv.end());
  std::reverse(xyz.begin(), xyz.end());
  const auto backward = FitMultilevelBSpline(uv, xyz, {}, options);
  double worst = 0.0;
  for (std::size_t k = 0; k < forward.Lattice.Size(); ++k)
    worst = std::max(worst, (forward.Lattice.Points()[k] - backward.Lattice.Points()[k]).norm());
  EXPECT_LT(worst, 1e-12);
}
