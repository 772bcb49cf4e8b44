// The least-squares level against the normal equations built point by point and solved densely,
// on every level the span moments are carried up to; and the faithful coarse levels it gives a
// multilevel fit of a sphere, where the paper's approximation sinks inside it.
#include "CubicBSpline.h"
#include "LeastSquaresLevel.h"
#include "MultilevelBSplineFit.h"
#include "SpanMoments.h"
#include "SyntheticPatches.h"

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
// The third-derivative energy E = G^T K G of the lattice, by 4-point Gauss quadrature on each
// span in its local coordinates (s, t): rho^3 f_sss^2 + 3 rho f_sst^2 + 3 / rho f_stt^2 +
// f_ttt^2 / rho^3, rho the span's height over its width
Eigen::MatrixXd DenseThirdDerivativeEnergy(const BSplineLattice& lattice)
{
  const double nodes[4] = { 0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
    0.9305681557970263 };
  const double weights[4] = { 0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
    0.1739274225687269 };
  const double third[4] = { -1.0, 3.0, -3.0, 1.0 };
  const double rho = lattice.SpanWidthV() / lattice.SpanWidthU();
  const double termWeights[4] = { rho * rho * rho, 3.0 * rho, 3.0 / rho, 1.0 / (rho * rho * rho) };
  const Eigen::Index m = static_cast<Eigen::Index>(lattice.Size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(m, m);
  for (int j = 0; j < lattice.SpansV(); ++j)
    for (int i = 0; i < lattice.SpansU(); ++i)
      for (int qs = 0; qs < 4; ++qs)
        for (int qt = 0; qt < 4; ++qt)
        {
          // the basis' derivatives of order 0 to 3 along s and along t at the node
          double ds[4][4], dt[4][4];
          CubicBSpline::Values(nodes[qs], ds[0]);
          CubicBSpline::Derivatives(nodes[qs], ds[1]);
          CubicBSpline::SecondDerivatives(nodes[qs], ds[2]);
          CubicBSpline::Values(nodes[qt], dt[0]);
          CubicBSpline::Derivatives(nodes[qt], dt[1]);
          CubicBSpline::SecondDerivatives(nodes[qt], dt[2]);
          for (int c = 0; c < 4; ++c)
            ds[3][c] = dt[3][c] = third[c];
          for (int term = 0; term < 4; ++term) // d^(3 - term)/ds d^term/dt
          {
            Eigen::VectorXd d = Eigen::VectorXd::Zero(m);
            for (int l = 0; l < 4; ++l)
              for (int c = 0; c < 4; ++c)
                d((i + c) + (j + l) * lattice.SizeU()) = ds[3 - term][c] * dt[term][l];
            k += weights[qs] * weights[qt] * termWeights[term] * d * d.transpose();
          }
        }
  return k;
}

Eigen::MatrixXd DenseFit(const Points2& uv, const Points3& values, const BSplineLattice& prior,
  double& residualSquares, double smoothing = 0.0)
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
  const double perSpan = static_cast<double>(uv.size()) / (prior.SpansU() * prior.SpansV());
  const Eigen::MatrixXd energy = smoothing > 0.0
    ? Eigen::MatrixXd(smoothing * perSpan * DenseThirdDerivativeEnergy(prior))
    : Eigen::MatrixXd::Zero(m, m);
  const Eigen::MatrixXd g = (a + energy + Eigen::MatrixXd(ridge.asDiagonal()))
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
    for (const double smoothing : { 0.0, 0.3 }) // (spans twice as high as wide at every level)
    {
      SCOPED_TRACE("smoothing " + std::to_string(smoothing));
      double squares = 0.0, expectedSquares = 0.0;
      const BSplineLattice fit = FitLevelLeastSquares(moments, prior, squares, smoothing);
      const Eigen::MatrixXd expected = DenseFit(uv, values, prior, expectedSquares, smoothing);
      double worst = 0.0;
      for (std::size_t k = 0; k < fit.Size(); ++k)
        worst = std::max(
          worst, (fit.Points()[k] - expected.row(static_cast<Eigen::Index>(k)).transpose()).norm());
      EXPECT_LT(worst, 1e-7 * expected.cwiseAbs().maxCoeff());
      EXPECT_NEAR(squares, expectedSquares, 1e-9 * (1.0 + expectedSquares));
    }
    if (level < 2)
      moments = moments.Coarsened();
  }
}

TEST(LeastSquaresLevel, CoarseLevelsStandOnTheSurfaceTheyApproximate)
{
  // a square piece of the unit sphere (a cube's face projected, half-width 0.48), 36,100 points
  // evenly in its parameters; three levels from 2 x 2 spans: the least-squares levels stand on
  // the sphere, the paper's approximation stands inside it
  const auto piece = synthetic::CubeFaceOnTheSphere(190, 0.48);
  const Points2& uv = piece.UV;
  const Points3& xyz = piece.Points;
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
  options.Method = LevelFit::LeastSquares;
  options.Smoothing = 0.02; // (a transfer's bases: DefaultTransferSmoothing)
  const double smoothed = p99(FitMultilevelBSpline(uv, xyz, {}, options));
  EXPECT_LT(smoothed, 0.002);
  EXPECT_GT(smoothed, faithful); // (the smoothing did act)
  options.Smoothing = 0.0;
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

TEST(LeastSquaresLevel, SmoothingLeavesAQuadraticAloneAndDampsWavesAsItSays)
{
  // a quadratic surface, and the same plus waves along u (the finest lattice has 16 x 16 spans):
  // smoothed, the levels keep the quadratic to rounding, and a wave of L spans by about
  // 1 / (1 + smoothing (2 pi / L)^6), as LeastSquaresLevel.h says
  Points2 uv;
  Points3 quadratic;
  const int n = 160;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const double u = (i + 0.5) / n, v = (j + 0.5) / n;
      uv.emplace_back(u, v);
      const double z = 0.3 * u * u - 0.2 * u * v + 0.5 * v * v - 0.1 * u;
      quadratic.emplace_back(u, v, z);
    }
  MultilevelFitOptions options;
  options.NumberOfLevels = 4;
  options.Method = LevelFit::LeastSquares;
  options.Smoothing = 1.0;
  const auto fit = FitMultilevelBSpline(uv, quadratic, {}, options);
  double worst = 0.0;
  for (std::size_t c = 0; c < uv.size(); ++c)
    worst = std::max(worst, (fit.Lattice.Evaluate(uv[c].x(), uv[c].y()) - quadratic[c]).norm());
  EXPECT_LT(worst, 1e-10);
  auto waveLeft = [&](double spans, double smoothing) {
    Points3 waved = quadratic;
    for (std::size_t c = 0; c < uv.size(); ++c)
      waved[c].z() += 0.01 * std::sin(2 * M_PI * 16 / spans * uv[c].x());
    options.Smoothing = smoothing;
    const auto smoothed = FitMultilevelBSpline(uv, waved, {}, options);
    double largest = 0.0; // (away from the border, where the energy's natural ends bend it)
    for (std::size_t c = 0; c < uv.size(); ++c)
      if (uv[c].minCoeff() > 0.2 && uv[c].maxCoeff() < 0.8)
        largest = std::max(largest,
          std::abs(smoothed.Lattice.Evaluate(uv[c].x(), uv[c].y()).z() - quadratic[c].z()));
    return largest / 0.01;
  };
  auto said = [](double spans, double smoothing) {
    return 1.0 / (1.0 + smoothing * std::pow(2 * M_PI / spans, 6));
  };
  EXPECT_NEAR(waveLeft(4.0, 0.0), 1.0, 0.03); // (16 spans hold a 4-span wave)
  for (const auto& [spans, smoothing] : std::vector<std::pair<double, double>>{
         { 8.0, 1.0 }, { 6.0, 1.0 }, { 4.0, 0.1 }, { 4.0, 0.02 } })
    EXPECT_NEAR(waveLeft(spans, smoothing), said(spans, smoothing), 0.05)
      << "a wave of " << spans << " spans smoothed by " << smoothing;
  options.Smoothing = -1.0;
  EXPECT_THROW(FitMultilevelBSpline(uv, quadratic, {}, options), std::exception);
  options.Method = LevelFit::Approximation; // (refused though MBA's levels would ignore it)
  EXPECT_THROW(FitMultilevelBSpline(uv, quadratic, {}, options), std::exception);
  options.Smoothing = std::nan("");
  EXPECT_THROW(FitMultilevelBSpline(uv, quadratic, {}, options), std::exception);
}
