#include "DelaunayTriangulation2.h"
#include "DetailExtraction.h"
#include "DetailTransfer.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace pointdetail;

namespace
{
const std::vector<synthetic::Bump> Bumps = { { 0.3, 0.3, 0.06, 0.01 }, { 0.7, 0.6, 0.06, 0.01 } };

// a grid over the unit square (parameters = (x, y)) lifted by `lift` (x, y) -> point
template <typename Lift>
std::pair<Points3, Points2> Surface(int n, Lift lift, double jitter = 0.3, unsigned seed = 2)
{
  const auto grid = synthetic::MakeBumpyGrid(n, {}, jitter, seed);
  Points3 points;
  for (const auto& q : grid.UV)
  {
    points.push_back(lift(q.x(), q.y()));
  }
  return { points, grid.UV };
}

// height of p over the base surface: its offset along the normal at its foot point
double HeightOver(const BSplineLattice& lattice, const Vector3& p, const Vector2& start)
{
  SurfaceSample at;
  ProjectOntoSurface(lattice, p, start, 0.5, 30, &at);
  return (p - at.Position).dot(at.Normal());
}

void ExpectBumpsKeptAndInPlace(const DetailTransferResult& result)
{
  // every point's height over the target's base is the source's detail height (w = 1)
  double largest = 0.0;
  for (std::size_t i = 0; i < result.Points.size(); ++i)
  {
    const double height = HeightOver(result.TargetBase, result.Points[i], result.UV[i]);
    largest = std::max(largest, std::abs(height - result.SourceDetail[i].z()));
  }
  EXPECT_LT(largest, 0.02 * 0.01);
  // and each bump's top is where it was in the parameter domain
  for (const auto& bump : Bumps)
  {
    std::size_t top = 0;
    double best = -1.0;
    for (std::size_t i = 0; i < result.Points.size(); ++i)
    {
      if ((result.UV[i] - Vector2(bump.X, bump.Y)).norm() < bump.Radius &&
        result.SourceDetail[i].z() > best)
      {
        best = result.SourceDetail[i].z();
        top = i;
      }
    }
    EXPECT_LT((result.UV[top] - Vector2(bump.X, bump.Y)).norm(), 0.015);
    EXPECT_GT(best, 0.8 * bump.Height); // the coarse base takes little of the bump
  }
}

DetailTransferOptions Coarse()
{
  DetailTransferOptions options;
  options.Levels = 1; // 2 x 2 spans: the bumps are detail, the cap's curvature base
  options.Scale = 1.0;
  return options;
}
} // namespace

TEST(DetailTransfer, BumpsOnAPlaneKeepTheirHeightsOnASphereCap)
{
  const auto source = synthetic::MakeBumpyGrid(100, Bumps);
  const auto capSampled =
    Surface(80, [](double x, double y) { return synthetic::SphereCap(1.5)(x, y).first; });
  const Points3& cap =
    capSampled.first; // (not a structured binding: C++17 lambdas cannot capture one)
  const Points2& capUV = capSampled.second;
  const auto result =
    TransferDetail(source.Points, source.UV, source.Normals, cap, capUV, Coarse());
  ExpectBumpsKeptAndInPlace(result);
}

TEST(DetailTransfer, BumpsOnAPlaneKeepTheirHeightsOnACylinder)
{
  const auto source = synthetic::MakeBumpyGrid(100, Bumps);
  const synthetic::CylinderBend roll{ 0.8 };
  const auto tubeSampled =
    Surface(80, [&](double x, double y) { return roll(Vector3(x, y, 0.0)); });
  const Points3& tube = tubeSampled.first;
  const Points2& tubeUV = tubeSampled.second;
  const auto result =
    TransferDetail(source.Points, source.UV, source.Normals, tube, tubeUV, Coarse());
  ExpectBumpsKeptAndInPlace(result);
}

TEST(DetailTransfer, TheScaleFollowsTheSizesOfTheBaseSurfaces)
{
  const auto source = synthetic::MakeBumpyGrid(60, Bumps);
  const auto bigSampled =
    Surface(60, [](double x, double y) { return Vector3(3 * x, 3 * y, 0.0); });
  const Points3& big = bigSampled.first;
  const Points2& bigUV = bigSampled.second;
  DetailTransferOptions options = Coarse();
  options.Scale = 0.0;
  const auto result = TransferDetail(source.Points, source.UV, {}, big, bigUV, options);
  EXPECT_NEAR(result.Scale, 3.0, 0.01);
}

TEST(DetailTransfer, OnlyTheFineBandMovesWhenTheBaseKeepsTheWaves)
{
  // the source: large waves plus small bumps; the target: a plane
  const std::vector<synthetic::Bump> small = { { 0.5, 0.5, 0.03, 0.004 } };
  auto waves = [](double x, double y) {
    return 0.05 * std::sin(4 * M_PI * x) * std::sin(4 * M_PI * y);
  };
  const auto grid = synthetic::MakeBumpyGrid(120, small, 0.3, 4);
  Points3 source = grid.Points;
  for (std::size_t i = 0; i < source.size(); ++i)
  {
    source[i].z() += waves(grid.UV[i].x(), grid.UV[i].y());
  }
  const auto planeSampled = Surface(60, [](double x, double y) { return Vector3(x, y, 0.0); });
  const Points3& plane = planeSampled.first;
  const Points2& planeUV = planeSampled.second;
  auto transferred = [&](int levels) {
    DetailTransferOptions options;
    options.Levels = levels;
    options.Scale = 1.0;
    return TransferDetail(source, grid.UV, {}, plane, planeUV, options);
  };
  // fine band only: the base (4 levels, 16 spans, 8 a wave) keeps the waves, the bump moves:
  // on the plane it stands as high as its detail over the source's base (the part of it the
  // base, the best surface of 16 spans, does not hold: most of it)
  const auto fine = transferred(4);
  double wave = 0.0, bump = 0.0, bumpDetail = 0.0;
  for (std::size_t i = 0; i < fine.Points.size(); ++i)
  {
    const double height = fine.Points[i].z();
    if ((fine.UV[i] - Vector2(0.5, 0.5)).norm() < 0.005)
    {
      bump = std::max(bump, height);
      bumpDetail = std::max(bumpDetail, fine.SourceDetail[i].z());
    }
    if ((fine.UV[i] - Vector2(0.5, 0.5)).norm() > 0.1 && fine.UV[i].minCoeff() > 0.1 &&
      fine.UV[i].maxCoeff() < 0.9)
    {
      wave = std::max(wave, std::abs(height));
    }
  }
  EXPECT_NEAR(bump, bumpDetail, 0.05 * bumpDetail);
  EXPECT_GT(bumpDetail, 0.6 * 0.004);
  EXPECT_LT(wave, 0.05 * 0.1); // less than a tenth of the waves came along
  // all bands: one level (2 spans, a wave each) cannot hold the waves, so they move too
  const auto all = transferred(1);
  double allWave = 0.0;
  for (std::size_t i = 0; i < all.Points.size(); ++i)
  {
    allWave = std::max(allWave, std::abs(all.Points[i].z()));
  }
  EXPECT_GT(allWave, 0.03);
}

TEST(DetailTransfer, FeaturesLandOnTheirPartners)
{
  // the source's bump at (0.3, 0.3) is a feature whose partner on the target is (0.45, 0.4)
  const auto source = synthetic::MakeBumpyGrid(100, Bumps);
  const auto planeSampled = Surface(60, [](double x, double y) { return Vector3(x, y, 0.0); });
  const Points3& plane = planeSampled.first;
  const Points2& planeUV = planeSampled.second;
  DetailTransferOptions options = Coarse();
  options.SourceFeatures = { Vector2(0.3, 0.3), Vector2(0.7, 0.6) };
  options.TargetFeatures = { Vector2(0.45, 0.4), Vector2(0.7, 0.6) };
  const auto result =
    TransferDetail(source.Points, source.UV, source.Normals, plane, planeUV, options);
  EXPECT_GT(result.SmallestWarpJacobian, 0.0);
  std::size_t top = 0;
  for (std::size_t i = 0; i < result.Points.size(); ++i)
  {
    if ((source.UV[i] - Vector2(0.3, 0.3)).norm() < 0.06 &&
      result.Points[i].z() > result.Points[top].z())
    {
      top = i;
    }
  }
  EXPECT_LT((result.UV[top] - Vector2(0.45, 0.4)).norm(), 0.015);
}

TEST(DetailTransfer, ABeltRemovesTheSeam)
{
  // the source's detail: waves of wavelength 0.2 (finer than the 4-span base), at a crest on
  // the transferred region's left side u = 0.3; the target: a plane, no detail of its own
  const double amplitude = 0.005;
  const auto sourceSampled = Surface(
    100,
    [&](double x, double y) {
      return Vector3(x, y, amplitude * std::cos(2 * M_PI * (x - 0.3) / 0.2));
    },
    0.0);
  const Points3& source = sourceSampled.first;
  const Points2& sourceUV = sourceSampled.second; // a regular grid: the row below has every sample

  const auto targetSampled = Surface(100, [](double x, double y) { return Vector3(x, y, 0.0); });
  const Points3& target = targetSampled.first;
  const Points2& targetUV = targetSampled.second;
  auto jump = [&](const std::array<double, 4>& effective, const std::array<double, 4>& filter) {
    DetailTransferOptions options;
    options.Levels = 2;
    options.Scale = 1.0;
    options.Belt = BlendingFunction::Rectangle(effective, filter);
    const auto result = TransferDetail(source, sourceUV, {}, target, targetUV, options);
    // the largest change of the placed height between neighbouring samples along v = 0.5,
    // across the region's left side
    std::vector<std::pair<double, double>> row; // (u, height)
    for (std::size_t i = 0; i < result.UV.size(); ++i)
    {
      if (std::abs(result.UV[i].y() - 0.505) < 0.004 && result.UV[i].x() > 0.15 &&
        result.UV[i].x() < 0.45)
      {
        row.emplace_back(result.UV[i].x(), result.Points[i].z());
      }
    }
    std::sort(row.begin(), row.end());
    double largest = 0.0;
    for (std::size_t k = 1; k < row.size(); ++k)
    {
      largest = std::max(largest, std::abs(row[k].second - row[k - 1].second));
    }
    return largest;
  };
  const double withBelt = jump({ 0.3, 0.7, 0.3, 0.7 }, { 0.2, 0.8, 0.2, 0.8 });
  const double withoutBelt =
    jump({ 0.3, 0.7, 0.3, 0.7 }, { 0.3 - 1e-9, 0.7 + 1e-9, 0.3 - 1e-9, 0.7 + 1e-9 });
  // without a belt the crest starts at once (a jump of about the amplitude); with one the
  // change between samples is bounded by the waves' own slope plus amplitude times the belt's
  // slope (1.5 / 0.1 per unit of u), over the sample spacing
  const double spacing = 1.0 / 99;
  EXPECT_GT(withoutBelt, 0.7 * amplitude);
  EXPECT_LT(withBelt, spacing * (2 * M_PI / 0.2 * amplitude + 1.5 / 0.1 * amplitude))
    << withoutBelt;
  EXPECT_LT(withBelt, 0.6 * withoutBelt);
}

TEST(DetailTransfer, NarrowBumpsKeepTheirHeightsOverASphereAtThreeLevels)
{
  // a dozen bumps of height 0.02 and radius 0.05 (a sixth of a span of the 3-level bases) on a
  // plane, onto a piece of the unit sphere (a cube's face projected, half-width 0.48): over the
  // sphere each source point stands as high as it stood over the plane. The source's base, the
  // best approximation at 8 x 8 spans, would keep a bump's local mean (0.29 of its height) and
  // leave it behind; smoothed, both bases are low-passes and the bumps move nearly whole.
  std::vector<synthetic::Bump> narrow;
  std::mt19937 random(1);
  std::uniform_real_distribution<double> centre(0.15, 0.85);
  while (narrow.size() < 12)
  {
    const double x = centre(random), y = centre(random);
    narrow.push_back({ x, y, 0.05, 0.02 });
  }
  const auto source = synthetic::MakeBumpyGrid(200, narrow, 0.3, 3);
  const auto sphere = synthetic::CubeFaceOnTheSphere(190, 0.48);
  auto worstHeights = [&](double smoothing) {
    DetailTransferOptions options;
    options.Levels = 3;
    options.Scale = 1.0;
    options.Smoothing = smoothing;
    const auto result =
      TransferDetail(source.Points, source.UV, {}, sphere.Points, sphere.UV, options);
    std::vector<double> off;
    for (std::size_t c = 0; c < result.Points.size(); ++c)
      off.push_back(std::abs(result.Points[c].norm() - 1.0 - source.Points[c].z()) / 0.02);
    std::sort(off.begin(), off.end());
    return off[off.size() * 99 / 100];
  };
  EXPECT_LT(worstHeights(DefaultTransferSmoothing), 0.15);
  EXPECT_GT(worstHeights(0.0), 0.2)
    << "the best approximation was expected to keep the bumps' means";
}

TEST(DetailTransfer, APatchsDetailMovedOntoItselfGivesItBack)
{
  // the bases smoothed alike: the detail's band is the same on both, so nothing is lost or added
  const auto source = synthetic::MakeBumpyGrid(80, Bumps);
  DetailTransferOptions options;
  options.Levels = 3;
  ASSERT_GT(options.Smoothing, 0.0);
  const auto result =
    TransferDetail(source.Points, source.UV, {}, source.Points, source.UV, options);
  EXPECT_NEAR(result.Scale, 1.0, 1e-12);
  double worst = 0.0;
  for (std::size_t c = 0; c < source.Points.size(); ++c)
    worst = std::max(worst, (result.Points[c] - source.Points[c]).norm());
  EXPECT_LT(worst, 1e-9);
}

TEST(DetailTransfer, BadInputIsRefused)
{
  const auto source = synthetic::MakeBumpyGrid(20, Bumps);
  Points2 outside = source.UV;
  outside[3] = Vector2(1.5, 0.5);
  EXPECT_THROW(
    TransferDetail(source.Points, outside, {}, source.Points, source.UV, {}), std::exception);
  EXPECT_THROW(
    TransferDetail(source.Points, source.UV, {}, { Vector3::Zero() }, { Vector2::Zero() }, {}),
    std::exception);
  EXPECT_THROW(
    TransferDetail(source.Points, source.UV, { Vector3::UnitZ() }, source.Points, source.UV, {}),
    std::exception);
  DetailTransferOptions options;
  options.SourceFeatures = { Vector2(0.5, 0.5) };
  EXPECT_THROW(TransferDetail(source.Points, source.UV, {}, source.Points, source.UV, options),
    std::exception);
  options.SourceFeatures.clear();
  options.Scale = -1.0;
  EXPECT_THROW(TransferDetail(source.Points, source.UV, {}, source.Points, source.UV, options),
    std::exception);
  options.Scale = 0.0;
  options.Smoothing = -0.1;
  EXPECT_THROW(TransferDetail(source.Points, source.UV, {}, source.Points, source.UV, options),
    std::exception);
}
