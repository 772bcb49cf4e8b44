#include "DetailExtraction.h"
#include "DetailMapping.h"
#include "MultilevelBSplineFit.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

using namespace pointdetail;

namespace
{
const std::vector<synthetic::Bump> Bumps = { { 0.3, 0.3, 0.12, 0.02 }, { 0.7, 0.35, 0.12, 0.02 },
  { 0.5, 0.7, 0.15, 0.02 }, { 0.08, 0.9, 0.07, 0.02 } };

MultilevelFitResult Fit(const synthetic::GridPatch& patch, int levels)
{
  MultilevelFitOptions options;
  options.NumberOfLevels = levels;
  options.InitialSpansU = options.InitialSpansV = 1;
  return FitMultilevelBSpline(patch.UV, patch.Points, {}, options);
}
} // namespace

TEST(DetailCoordinates, RoundTripIsExact)
{
  const auto patch = synthetic::MakeBumpyGrid(50, Bumps);
  for (int levels : { 1, 3, 6 })
  {
    for (bool project : { false, true })
    {
      const auto fit = Fit(patch, levels);
      DetailExtractionOptions options;
      options.ProjectToBaseSurface = project;
      const auto detail =
        ExtractDetail(fit.Lattice, patch.UV, patch.Points, patch.Normals, options);
      DetailMapping mapping(detail.UV, detail.Detail, detail.NormalCoefficients);
      Points3 mapped, normals;
      mapping.Map(fit.Lattice, 1.0, mapped, &normals);
      for (std::size_t i = 0; i < mapped.size(); ++i)
      {
        ASSERT_LT((mapped[i] - patch.Points[i]).norm(), 1e-12) << "levels " << levels;
        ASSERT_LT((normals[i] - patch.Normals[i]).norm(), 1e-10);
        // the detail really is the affine coordinates of the contract
        EXPECT_LT(
          (ReconstructPoint(fit.Lattice, detail.UV[i], detail.Detail[i]) - patch.Points[i]).norm(),
          1e-12);
      }
    }
  }
}

TEST(DetailCoordinates, FootPointMakesTheDetailAHeight)
{
  const auto patch = synthetic::MakeBumpyGrid(50, Bumps);
  for (int levels : { 1, 2, 4 })
  {
    const auto fit = Fit(patch, levels);
    const auto detail = ExtractDetail(fit.Lattice, patch.UV, patch.Points, {}, {});
    std::size_t outside = 0;
    for (std::size_t i = 0; i < patch.Points.size(); ++i)
    {
      // every point, the rim's too, whose foot points leave the domain
      const Vector2& q = detail.UV[i];
      outside += q.x() < 0.0 || q.x() > 1.0 || q.y() < 0.0 || q.y() > 1.0 ? 1 : 0;
      const SurfaceSample s = fit.Lattice.Sample(q.x(), q.y());
      const Vector3 tangential = detail.Detail[i].x() * s.Du + detail.Detail[i].y() * s.Dv;
      ASSERT_LT(tangential.norm(), 1e-9) << "levels " << levels << ", point " << i;
    }
    EXPECT_EQ(detail.TangentialPoints, 0u);
    EXPECT_LT(detail.MaximumTangentialOffset, 1e-9);
    if (levels == 1)
    {
      EXPECT_GT(outside, 0u) << "no foot point left the domain: the test tests nothing there";
    }
  }
}

// A point whose foot point lies a span and a half beyond the domain's edge: the default margin
// reaches it; held at half a span it keeps a tangential part, and the result counts it.
TEST(DetailCoordinates, AFootPointBeyondTheMarginIsCounted)
{
  const BSplineLattice plane = synthetic::PlaneLattice(4); // spans of 0.25
  const Points3 far = { Vector3(1.375, 0.5, 0.01) };
  const Points2 start = { Vector2(0.99, 0.5) };
  const auto reached = ExtractDetail(plane, start, far, {}, {});
  EXPECT_EQ(reached.TangentialPoints, 0u);
  EXPECT_NEAR(reached.UV[0].x(), 1.375, 1e-9);
  EXPECT_NEAR(reached.Detail[0].z(), 0.01, 1e-9);

  DetailExtractionOptions halfASpan;
  halfASpan.DomainMargin = 0.5;
  const auto held = ExtractDetail(plane, start, far, {}, halfASpan);
  EXPECT_EQ(held.TangentialPoints, 1u);
  EXPECT_NEAR(held.UV[0].x(), 1.125, 1e-12);
  EXPECT_GT(held.MaximumTangentialOffset, 0.2);
  EXPECT_LT((ReconstructPoint(plane, held.UV[0], held.Detail[0]) - far[0]).norm(), 1e-12)
    << "the point is still reproduced";
}

// A plane with bumps whose lattice is bent around a cylinder: every bump keeps its height along
// the new normal, at every level, rim and corners included; moving the points by the lattice's
// displacement alone (classic FFD) distorts them more.
TEST(DetailCoordinates, BumpsKeepTheirHeightWhenTheBaseIsBent)
{
  const auto patch = synthetic::MakeBumpyGrid(80, Bumps, 0.3);
  const synthetic::CylinderBend bend{ 0.6 };
  std::vector<double> toBend; // per level: the worst distance to the exact bend, in bump heights
  for (int levels = 2; levels <= 6; ++levels)
  {
    const auto fit = Fit(patch, levels);
    const auto detail = ExtractDetail(fit.Lattice, patch.UV, patch.Points, patch.Normals, {});
    BSplineLattice bent = fit.Lattice;
    for (auto& c : bent.Points())
    {
      c = bend(c);
    }
    DetailMapping mapping(detail.UV, detail.Detail, detail.NormalCoefficients);
    Points3 mapped, normals;
    mapping.Map(bent, 1.0, mapped, &normals);

    double worstDistance = 0.0;
    double worstFFD = 0.0;
    for (std::size_t i = 0; i < mapped.size(); ++i)
    {
      // how far each point is from where the exact bend puts it, relative to the bent base
      // surface's own departure from the cylinder at that point
      const Vector3 base = bent.Evaluate(detail.UV[i].x(), detail.UV[i].y());
      const double baseHeight = bend.Height(base);
      const double original =
        patch.Points[i].z() - fit.Lattice.Evaluate(detail.UV[i].x(), detail.UV[i].y()).z();
      worstDistance =
        std::max(worstDistance, std::abs(bend.Height(mapped[i]) - baseHeight - original));
      const Vector3 ffd =
        patch.Points[i] + (base - fit.Lattice.Evaluate(detail.UV[i].x(), detail.UV[i].y()));
      worstFFD = std::max(worstFFD, std::abs(bend.Height(ffd) - baseHeight - original));
    }
    for (const auto& bump : Bumps)
    {
      double before = 0.0, after = 0.0;
      for (std::size_t i = 0; i < mapped.size(); ++i)
      {
        const Vector3& p = patch.Points[i];
        if ((p.head<2>() - Vector2(bump.X, bump.Y)).norm() < bump.Radius)
        {
          const Vector2& q = detail.UV[i];
          before = std::max(before, p.z() - fit.Lattice.Evaluate(q.x(), q.y()).z());
          after =
            std::max(after, bend.Height(mapped[i]) - bend.Height(bent.Evaluate(q.x(), q.y())));
        }
      }
      EXPECT_NEAR(after, before, 0.02 * bump.Height)
        << "levels " << levels << " bump at " << bump.X << "," << bump.Y;
    }
    EXPECT_LT(worstDistance, 0.1 * 0.02) << "levels " << levels;
    EXPECT_GT(worstFFD, 2.0 * worstDistance) << "levels " << levels;
    double worstAbsolute = 0.0;
    for (std::size_t i = 0; i < mapped.size(); ++i)
    {
      worstAbsolute = std::max(worstAbsolute, (mapped[i] - bend(patch.Points[i])).norm());
    }
    toBend.push_back(worstAbsolute / 0.02);
  }
  // where the points end up converges to the exact bend as the base surface does (by about 4
  // a level here, from 3.5 bump heights at 2 levels to 0.02 at 6)
  for (std::size_t k = 1; k < toBend.size(); ++k)
  {
    EXPECT_LT(toBend[k], toBend[k - 1] / 3.0) << "levels " << k + 2;
  }
  EXPECT_LT(toBend.back(), 0.025) << ::testing::PrintToString(toBend);
}

TEST(DetailCoordinates, IncrementalUpdateEqualsFullMapping)
{
  const auto patch = synthetic::MakeBumpyGrid(60, Bumps);
  const auto fit = Fit(patch, 6);
  const auto detail = ExtractDetail(fit.Lattice, patch.UV, patch.Points, patch.Normals, {});
  DetailMapping mapping(detail.UV, detail.Detail, detail.NormalCoefficients);
  Points3 points, normals;
  mapping.Map(fit.Lattice, 1.0, points, &normals);
  BSplineLattice edited = fit.Lattice;
  edited(15, 17) += Vector3(0.01, -0.02, 0.1);
  edited(16, 17) += Vector3(0.0, 0.0, 0.05);
  const std::size_t updated = mapping.Update(fit.Lattice, edited, 1.0, points, &normals);
  EXPECT_GT(updated, 0u);
  EXPECT_LT(updated, patch.Points.size() / 20);
  Points3 full, fullNormals;
  mapping.Map(edited, 1.0, full, &fullNormals);
  for (std::size_t i = 0; i < full.size(); ++i)
  {
    EXPECT_EQ(points[i], full[i]);
    EXPECT_EQ(normals[i], fullNormals[i]);
  }

  // an edit that moves every control point (the whole base bent): every point moves, in
  // storage order, to where a full mapping puts it
  BSplineLattice bent = edited;
  for (auto& c : bent.Points())
  {
    c.z() += 0.1 * c.x() * c.x();
  }
  EXPECT_EQ(mapping.Update(edited, bent, 1.0, points, &normals), patch.Points.size());
  mapping.Map(bent, 1.0, full, &fullNormals);
  for (std::size_t i = 0; i < full.size(); ++i)
  {
    ASSERT_EQ(points[i], full[i]) << "point " << i;
    ASSERT_EQ(normals[i], fullNormals[i]) << "point " << i;
  }
}

TEST(DetailCoordinates, DetailScaleScalesTheOffsetFromTheBase)
{
  const auto patch = synthetic::MakeBumpyGrid(30, Bumps);
  const auto fit = Fit(patch, 2);
  const auto detail = ExtractDetail(fit.Lattice, patch.UV, patch.Points, {}, {});
  DetailMapping mapping(detail.UV, detail.Detail, detail.NormalCoefficients);
  Points3 twice, base;
  mapping.Map(fit.Lattice, 2.0, twice, nullptr);
  mapping.Map(fit.Lattice, 0.0, base, nullptr);
  for (std::size_t i = 0; i < twice.size(); ++i)
  {
    EXPECT_LT((base[i] - fit.Lattice.Evaluate(detail.UV[i].x(), detail.UV[i].y())).norm(), 1e-14);
    EXPECT_LT(((twice[i] - base[i]) - 2.0 * (patch.Points[i] - base[i])).norm(), 1e-12);
  }
}

TEST(DetailCoordinates, TheFootPointIsFoundFromAPoorStartOnACurvedBase)
{
  // a base with a bump 0.3 high and 0.3 wide, as a lattice whose control net follows it; points
  // put 0.02 above known foot points (u, v), and the projection started 0.05 away: Newton's
  // method with its curvature terms must return (u, v) itself, where the offset is normal
  const auto lattice = synthetic::GraphLattice(16, synthetic::Bump{ 0.5, 0.5, 0.3, 0.3 });
  double worst = 0.0, worstTangential = 0.0;
  for (double u = 0.3; u <= 0.7 + 1e-9; u += 0.05)
  {
    for (double v = 0.3; v <= 0.7 + 1e-9; v += 0.05)
    {
      const SurfaceSample foot = lattice.Sample(u, v);
      const Vector3 p = foot.Position + 0.02 * foot.Normal();
      SurfaceSample at;
      const Vector2 found =
        ProjectOntoSurface(lattice, p, Vector2(u + 0.05, v - 0.05), 0.5, 12, &at);
      worst = std::max(worst, (found - Vector2(u, v)).norm());
      const Vector3 d = p - at.Position;
      worstTangential = std::max(worstTangential,
        std::hypot(d.dot(at.Du.normalized()), d.dot(at.Dv.normalized())) / d.norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worstTangential, 1e-9);
}

// The parameterization's (u, v) can lie far from the foot point on a coarse curved base: points
// 0.2 above the bump of the test above (beyond its centres of curvature in places, where the
// nearest point may be another than the one they were put over), each started 0.25 away, all
// reach a foot point, where their offset is normal; twelve steps left 8 of them short.
TEST(DetailCoordinates, EveryFootPointIsReachedFromAFarStart)
{
  const auto lattice = synthetic::GraphLattice(16, synthetic::Bump{ 0.5, 0.5, 0.3, 0.3 });
  Points2 start;
  Points3 points;
  for (double u = 0.3; u <= 0.7 + 1e-9; u += 0.02)
  {
    for (double v = 0.3; v <= 0.7 + 1e-9; v += 0.02)
    {
      const SurfaceSample at = lattice.Sample(u, v);
      points.push_back(at.Position + 0.2 * at.Normal());
      start.emplace_back(u < 0.5 ? u + 0.25 : u - 0.25, v < 0.5 ? v + 0.25 : v - 0.25);
    }
  }
  const auto detail = ExtractDetail(lattice, start, points, {}, {});
  EXPECT_EQ(detail.TangentialPoints, 0u);
  EXPECT_LT(detail.MaximumTangentialOffset, 1e-9);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    EXPECT_LT(
      (ReconstructPoint(lattice, detail.UV[i], detail.Detail[i]) - points[i]).norm(), 1e-12);
  }
}
