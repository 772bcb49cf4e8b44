#include "DetailExtraction.h"
#include "DetailMapping.h"
#include "DetailedPatch.h"
#include "KdTree.h"
#include "MultilevelBSplineFit.h"
#include "PatchPaste.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pointdetail;

namespace
{
// the flat host over [0,1]^2 (spacing 1/99) and its base surface
struct Host : synthetic::DetailedPatch
{
  Host()
    : DetailedPatch(synthetic::MakeBumpyGrid(100, {}, 0.3))
  {
  }
};

// a disk of radius 0.15 around (0.5, 0.5), sampled more finely than the host (1/140), carrying
// a bump of its own
const synthetic::Bump PatchBump{ 0.5, 0.5, 0.06, 0.02 };
synthetic::GridPatch DiskWithABump()
{
  const auto grid = synthetic::MakeBumpyGrid(141, { PatchBump }, 0.3, 11);
  synthetic::GridPatch disk;
  for (std::size_t i = 0; i < grid.Points.size(); ++i)
  {
    if ((grid.UV[i] - Vector2(0.5, 0.5)).norm() <= 0.15)
    {
      disk.Points.push_back(grid.Points[i]);
      disk.Normals.push_back(grid.Normals[i]);
      disk.UV.push_back(grid.UV[i]);
    }
  }
  return disk;
}

// height of p over the base surface: its offset along the normal at its foot point
double HeightOver(const BSplineLattice& lattice, const Vector3& p, const Vector2& start)
{
  SurfaceSample at;
  ProjectOntoSurface(lattice, p, start, 0.5, 20, &at);
  return (p - at.Position).dot(at.Normal());
}

BSplineLattice Bent(const BSplineLattice& lattice)
{
  const synthetic::CylinderBend bend{ 0.5 };
  BSplineLattice bent = lattice;
  for (auto& c : bent.Points())
  {
    c = bend(c);
  }
  return bent;
}
} // namespace

TEST(PatchPaste, CoversTheRegionUnderThePatchAndNothingElse)
{
  const Host host;
  const auto disk = DiskWithABump();
  const auto pasted =
    PastePatch(host.Lattice, host.Patch.Points, host.Patch.UV, disk.Points, disk.Normals, {});
  const double h = 1.0 / 99;
  for (std::size_t i = 0; i < host.Patch.Points.size(); ++i)
  {
    const double r = (host.Patch.Points[i].head<2>() - Vector2(0.5, 0.5)).norm();
    if (r < 0.15 - 1.5 * h)
    {
      ASSERT_TRUE(pasted.Covered[i]) << r;
    }
    if (r > 0.15 + 0.5 * h)
    {
      ASSERT_FALSE(pasted.Covered[i]) << r;
    }
  }
  EXPECT_NEAR(pasted.Plane.Normal.z() * pasted.Plane.Normal.z(), 1.0, 1e-9);
  EXPECT_NEAR(pasted.PatchSpacing, 1.0 / 140, 0.3 / 140);
  // on a flat host the patch's parameters are its (x, y) and its detail is its height
  for (std::size_t i = 0; i < disk.Points.size(); ++i)
  {
    ASSERT_LT((pasted.Detail.UV[i] - disk.UV[i]).norm(), 1e-6);
    ASSERT_NEAR(pasted.Detail.Detail[i].z(), disk.Points[i].z(), 1e-6);
  }
}

TEST(PatchPaste, ThePatchFollowsABentHostKeepingItsDetailWithoutASeam)
{
  const Host host;
  const auto disk = DiskWithABump();
  const auto pasted =
    PastePatch(host.Lattice, host.Patch.Points, host.Patch.UV, disk.Points, disk.Normals, {});
  const BSplineLattice bent = Bent(host.Lattice);

  DetailMapping patchMapping(
    pasted.Detail.UV, pasted.Detail.Detail, pasted.Detail.NormalCoefficients);
  Points3 patchAfter;
  patchMapping.Map(bent, 1.0, patchAfter, nullptr);
  DetailMapping hostMapping(host.Detail.UV, host.Detail.Detail, host.Detail.NormalCoefficients);
  Points3 hostAfter;
  hostMapping.Map(bent, 1.0, hostAfter, nullptr);

  // the patch rode with the bend: every point keeps its height over the base within 2% of the
  // bump's, and the bump's top is still over the middle of the region
  std::size_t top = 0;
  for (std::size_t i = 0; i < disk.Points.size(); ++i)
  {
    const double height = HeightOver(bent, patchAfter[i], pasted.Detail.UV[i]);
    ASSERT_NEAR(height, disk.Points[i].z(), 0.02 * PatchBump.Height) << i;
    if (disk.Points[i].z() > disk.Points[top].z())
    {
      top = i;
    }
  }
  EXPECT_LT((patchAfter[top] - bent.Evaluate(0.5, 0.5)).norm(), PatchBump.Height + 2.0 / 140);

  // the seam: every place of the bent base around the patch's rim has a point of the patch or
  // of the host's remaining points within the host's sampling spacing
  Points3 composite = patchAfter;
  for (std::size_t i = 0; i < hostAfter.size(); ++i)
  {
    if (!pasted.Covered[i])
    {
      composite.push_back(hostAfter[i]);
    }
  }
  const KdTree<3> tree(composite);
  const double spacing = 1.0 / 99;
  double widest = 0.0;
  for (double r = 0.12; r <= 0.18; r += 0.005)
  {
    for (int k = 0; k < 360; ++k)
    {
      const Vector2 uv =
        Vector2(0.5, 0.5) + r * Vector2(std::cos(k * M_PI / 180), std::sin(k * M_PI / 180));
      widest =
        std::max(widest, std::sqrt(tree.Nearest(bent.Evaluate(uv.x(), uv.y())).SquaredDistance));
    }
  }
  EXPECT_LT(widest, spacing) << "the widest hole at the seam";
}

TEST(PatchPaste, TheFarSideOfAThinPartIsNotCovered)
{
  // the host folds back under itself: a hairpin, its top sheet at z = 0 for x up to 0.55, a
  // U-turn of radius 0.02, its bottom sheet at z = -0.04 running back; the patch, a flat disk
  // of radius 0.05, lies on the top sheet, and the search around it reaches the bottom one
  const double turn = M_PI * 0.02, length = 0.55 + turn + 0.55;
  auto hairpin = [&](const Vector2& uv) {
    const double s = uv.x() * length;
    if (s <= 0.55)
    {
      return Vector3(s, uv.y(), 0.0);
    }
    if (s <= 0.55 + turn)
    {
      const double phi = (s - 0.55) / 0.02;
      return Vector3(0.55 + 0.02 * std::sin(phi), uv.y(), -0.02 + 0.02 * std::cos(phi));
    }
    return Vector3(0.55 - (s - 0.55 - turn), uv.y(), -0.04);
  };
  const auto grid = synthetic::MakeBumpyGrid(120, {}, 0.0);
  Points3 host;
  for (const auto& uv : grid.UV)
  {
    host.push_back(hairpin(uv));
  }
  MultilevelFitOptions fitOptions;
  fitOptions.NumberOfLevels = 5; // 64 x 64 spans: the U-turn spans about four
  fitOptions.InitialSpansU = fitOptions.InitialSpansV = 4;
  const BSplineLattice lattice = FitMultilevelBSpline(grid.UV, host, {}, fitOptions).Lattice;
  Points3 disk;
  for (int j = -12; j <= 12; ++j)
  {
    for (int i = -12; i <= 12; ++i)
    {
      if (i * i + j * j <= 144)
      {
        disk.emplace_back(0.4 + 0.004 * i, 0.5 + 0.004 * j, 0.0);
      }
    }
  }
  auto count = [&](const PatchPasteResult& pasted, std::size_t& top, std::size_t& bottom) {
    top = bottom = 0;
    for (std::size_t i = 0; i < host.size(); ++i)
    {
      if (pasted.Covered[i] && (host[i].head<2>() - Vector2(0.4, 0.5)).norm() < 0.04)
      {
        ++(host[i].z() > -0.02 ? top : bottom);
      }
    }
  };
  std::size_t top = 0, bottom = 0;
  count(PastePatch(lattice, host, grid.UV, disk, {}, {}), top, bottom);
  EXPECT_GT(top, 20u);
  EXPECT_EQ(bottom, 0u);
  // without the test of the normal, the bottom sheet would count as covered
  PatchPasteOptions anyNormal;
  anyNormal.CoverageAngle = M_PI;
  count(PastePatch(lattice, host, grid.UV, disk, {}, anyNormal), top, bottom);
  EXPECT_GT(bottom, 20u);
}

TEST(PatchPaste, APatchAwayFromTheHostOrDegenerateIsAnError)
{
  const Host host;
  auto disk = DiskWithABump();
  Points3 far = disk.Points;
  for (auto& p : far)
  {
    p += Vector3(5.0, 0.0, 0.0);
  }
  EXPECT_THROW(
    PastePatch(host.Lattice, host.Patch.Points, host.Patch.UV, far, {}, {}), std::exception);
  // beside the host, within the search but not over it
  Points3 beside = disk.Points;
  for (auto& p : beside)
  {
    p += Vector3(0.0, 0.0, 0.0) + Vector3(0.66, 0.0, 0.0);
  }
  EXPECT_THROW(
    PastePatch(host.Lattice, host.Patch.Points, host.Patch.UV, beside, {}, {}), std::exception);
  const Points3 line = { Vector3(0.5, 0.5, 0), Vector3(0.5, 0.5, 0), Vector3(0.5, 0.5, 0),
    Vector3(0.5, 0.5, 0) };
  EXPECT_THROW(
    PastePatch(host.Lattice, host.Patch.Points, host.Patch.UV, line, {}, {}), std::exception);
  EXPECT_THROW(
    PastePatch(host.Lattice, host.Patch.Points, {}, disk.Points, {}, {}), std::exception);
  EXPECT_THROW(
    PastePatch(host.Lattice, host.Patch.Points, host.Patch.UV, { disk.Points[0] }, {}, {}),
    std::exception);
}
