#include "BlendingFunction.h"
#include "DetailExtraction.h"
#include "DetailMapping.h"
#include "DetailResampling.h"
#include "DetailedPatch.h"
#include "KdTree.h"
#include "MultilevelBSplineFit.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

using namespace pointdetail;

namespace
{
struct Scene : synthetic::DetailedPatch
{
  Scene()
    : DetailedPatch(synthetic::MakeBumpyGrid(80, { { 0.5, 0.5, 0.05, 0.01 } }, 0.2))
  {
  }
};

// the region around (0.5, 0.5) magnified twice out to 0.1, fading back to the identity at 0.4
// (one-to-one: the fading ring is compressed radially)
BSplineLattice Magnified(const BSplineLattice& lattice)
{
  BSplineLattice result = lattice;
  const Vector2 center(0.5, 0.5);
  for (auto& c : result.Points())
  {
    const Vector2 d = c.head<2>() - center;
    const double w = 1.0 - SmoothStep((d.norm() - 0.1) / 0.3);
    c.head<2>() = center + (1.0 + w) * d;
  }
  return result;
}

Points3 Mapped(const BSplineLattice& lattice, const Points2& uv, const Points3& detail)
{
  const Points3 noNormals;
  DetailMapping mapping(uv, detail, noNormals);
  Points3 points;
  mapping.Map(lattice, 1.0, points, nullptr);
  return points;
}

// the largest and smallest distance to the nearest other point, over the points in `keep`
template <typename Keep>
std::pair<double, double> NearestSpacingRange(const Points3& points, Keep keep)
{
  const KdTree<3> tree(points);
  std::vector<KdTree<3>::Neighbor> found;
  double largest = 0.0, smallest = 1e300;
  for (const auto& p : points)
  {
    if (keep(p))
    {
      tree.KNearest(p, 2, found);
      largest = std::max(largest, std::sqrt(found[1].SquaredDistance));
      smallest = std::min(smallest, std::sqrt(found[1].SquaredDistance));
    }
  }
  return { largest, smallest };
}
} // namespace

TEST(DetailResampling, AMagnifiedRegionIsFilledToTheOriginalDensity)
{
  const Scene scene;
  const BSplineLattice magnified = Magnified(scene.Lattice);
  const auto& d = scene.Detail;
  const auto result =
    ResampleDetail(scene.Lattice, magnified, d.UV, d.Detail, d.NormalCoefficients, {});
  EXPECT_GT(result.Inserted, 0u);

  auto core = [](const Vector3& p) { return (p.head<2>() - Vector2(0.5, 0.5)).norm() < 0.18; };
  const double original =
    NearestSpacingRange(scene.Patch.Points, [](const Vector3&) { return true; }).first;
  // without resampling the magnified core has holes twice the spacing
  const double stretched = NearestSpacingRange(Mapped(magnified, d.UV, d.Detail), core).first;
  EXPECT_GT(stretched, 1.8 * original);
  const double resampled =
    NearestSpacingRange(Mapped(magnified, result.UV, result.Detail), core).first;
  EXPECT_LE(resampled, 1.5 * original)
    << "before resampling " << stretched / original << " spacings";
}

// the samples inserted do not depend on the order of the input (nor on CGAL's shuffling):
// again, and on the points reversed, the same positions come out
TEST(DetailResampling, TheResultDoesNotDependOnTheInputOrder)
{
  const Scene scene;
  const BSplineLattice magnified = Magnified(scene.Lattice);
  const auto& d = scene.Detail;
  auto sortedPoints = [&](const Points2& uv, const Points3& detail) {
    const auto result = ResampleDetail(scene.Lattice, magnified, uv, detail, {}, {});
    Points3 points = Mapped(magnified, result.UV, result.Detail);
    std::sort(points.begin(), points.end(), [](const Vector3& a, const Vector3& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    return points;
  };
  const Points3 first = sortedPoints(d.UV, d.Detail);
  const Points3 again = sortedPoints(d.UV, d.Detail);
  const Points2 reversedUV(d.UV.rbegin(), d.UV.rend());
  const Points3 reversedDetail(d.Detail.rbegin(), d.Detail.rend());
  const Points3 reversed = sortedPoints(reversedUV, reversedDetail);
  ASSERT_GT(first.size(), d.UV.size());
  ASSERT_EQ(again.size(), first.size());
  ASSERT_EQ(reversed.size(), first.size());
  for (std::size_t k = 0; k < first.size(); ++k)
  {
    ASSERT_LT((again[k] - first[k]).norm(), 1e-12);
    ASSERT_LT((reversed[k] - first[k]).norm(), 1e-12);
  }
}

TEST(DetailResampling, OutsideTheRegionNothingChangesAndUndoIsExact)
{
  const Scene scene;
  const BSplineLattice magnified = Magnified(scene.Lattice);
  const auto& d = scene.Detail;
  const auto result =
    ResampleDetail(scene.Lattice, magnified, d.UV, d.Detail, d.NormalCoefficients, {});
  const Points3 after = Mapped(magnified, result.UV, result.Detail);
  const Points3 back = Mapped(scene.Lattice, result.UV, result.Detail);
  std::vector<char> present(d.UV.size(), 0);
  for (std::size_t k = 0; k < result.InputIds.size(); ++k)
  {
    const Index i = result.InputIds[k];
    if (i < 0)
    {
      continue;
    }
    present[static_cast<std::size_t>(i)] = 1;
    // undo: the kept points on the original lattice are the input points
    ASSERT_LT((back[k] - scene.Patch.Points[static_cast<std::size_t>(i)]).norm(), 1e-12);
    ASSERT_LT(k, result.Kept);
  }
  // every point beyond the edit (radius 0.4 plus two spans of support) is kept, unmoved
  for (std::size_t i = 0; i < d.UV.size(); ++i)
  {
    if ((d.UV[i] - Vector2(0.5, 0.5)).norm() > 0.4 + 2 * std::sqrt(2.0) / 16)
    {
      ASSERT_TRUE(present[i]) << i;
    }
  }
  for (std::size_t k = 0; k < result.InputIds.size(); ++k)
  {
    if (result.InputIds[k] >= 0 &&
      (result.UV[k] - Vector2(0.5, 0.5)).norm() > 0.4 + 2 * std::sqrt(2.0) / 16)
    {
      ASSERT_LT(
        (after[k] - scene.Patch.Points[static_cast<std::size_t>(result.InputIds[k])]).norm(),
        1e-12);
    }
  }
  // inserted points are combinations of nearby input points, weights summing to one, and
  // their parameter and detail are those combinations
  IndexList terms;
  std::vector<double> weights;
  for (std::size_t k = 0; k < result.InputIds.size(); ++k)
  {
    double sum = 0.0;
    Vector2 uv = Vector2::Zero();
    Vector3 detail = Vector3::Zero();
    result.Terms(k, terms, weights);
    for (std::size_t t = 0; t < terms.size(); ++t)
    {
      const auto i = static_cast<std::size_t>(terms[t]);
      sum += weights[t];
      uv += weights[t] * d.UV[i];
      detail += weights[t] * d.Detail[i];
      ASSERT_LT((d.UV[i] - result.UV[k]).norm(), 6.0 / 79); // a few spacings away at most
    }
    ASSERT_NEAR(sum, 1.0, 1e-12);
    ASSERT_LT((uv - result.UV[k]).norm(), 1e-12);
    ASSERT_LT((detail - result.Detail[k]).norm(), 1e-12);
  }
}

TEST(DetailResampling, ACompressedRingIsThinned)
{
  const Scene scene;
  const BSplineLattice magnified = Magnified(scene.Lattice);
  const auto& d = scene.Detail;
  const auto result =
    ResampleDetail(scene.Lattice, magnified, d.UV, d.Detail, d.NormalCoefficients, {});
  EXPECT_GT(result.Thinned, 0u);
  auto ring = [](const Vector3& p) {
    const double r = (p.head<2>() - Vector2(0.5, 0.5)).norm();
    return r > 0.3 && r < 0.36;
  };
  const double closest =
    NearestSpacingRange(scene.Patch.Points, [](const Vector3&) { return true; }).second;
  const double piled = NearestSpacingRange(Mapped(magnified, d.UV, d.Detail), ring).second;
  const double thinned =
    NearestSpacingRange(Mapped(magnified, result.UV, result.Detail), ring).second;
  EXPECT_LT(piled, 0.6 * closest);
  // no two samples closer than the thinning ratio (0.6) of the original spacing
  EXPECT_GT(thinned, 0.6 * closest) << "before thinning " << piled / closest << " spacings";
}

TEST(DetailResampling, WithoutAnEditNothingHappens)
{
  const Scene scene;
  const auto& d = scene.Detail;
  const auto result =
    ResampleDetail(scene.Lattice, scene.Lattice, d.UV, d.Detail, d.NormalCoefficients, {});
  EXPECT_EQ(result.DeformedPoints, 0u);
  EXPECT_EQ(result.Inserted, 0u);
  EXPECT_EQ(result.Thinned, 0u);
  EXPECT_EQ(result.UV.size(), d.UV.size());
}

TEST(DetailResampling, LatticesOfDifferentShapesAreAnError)
{
  const Scene scene;
  const auto& d = scene.Detail;
  EXPECT_THROW(
    ResampleDetail(scene.Lattice, scene.Lattice.Refined(), d.UV, d.Detail, {}, {}), std::exception);
  EXPECT_THROW(ResampleDetail(scene.Lattice, scene.Lattice, d.UV, {}, {}, {}), std::exception);
  Points2 uv = d.UV;
  uv[7] = Vector2(std::nan(""), 0.5);
  EXPECT_THROW(
    ResampleDetail(scene.Lattice, Magnified(scene.Lattice), uv, d.Detail, {}, {}), std::exception);
}
