#include "DetailExtraction.h"
#include "DetailMapping.h"
#include "MultilevelBSplineFit.h"
#include "StrokeSculpt.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

using namespace pointdetail;

namespace
{

// how far from the stroke line v = 0.5 the raise stays above half its peak
double HalfWidth(const BSplineLattice& lattice)
{
  const double peak = lattice.Evaluate(0.5, 0.5).z();
  double v = 0.5;
  while (v < 1.0 && lattice.Evaluate(0.5, v).z() > 0.5 * peak)
  {
    v += 0.001;
  }
  return v - 0.5;
}
} // namespace

TEST(StrokeSculpt, RaisesTheStrokeAndNothingBeyondItsSupport)
{
  const BSplineLattice flat = synthetic::PlaneLattice(32);
  const Points2 stroke = { Vector2(0.2, 0.5), Vector2(0.5, 0.5), Vector2(0.8, 0.5) };
  const Points3 lift(3, Vector3(0, 0, 0.05));
  StrokeOptions options;
  options.Coarsening = 2;
  const BSplineLattice sculpted = SculptAlongStroke(flat, stroke, lift, options);
  // as large as asked along the stroke, away from its ramped ends
  EXPECT_NEAR(sculpted.Evaluate(0.5, 0.5).z(), 0.05, 0.05 * 0.05);
  EXPECT_NEAR(
    sculpted.Evaluate(0.4, 0.5).z(), 0.05, 0.1 * 0.05); // the ends' ramp reaches in a little
  // a coarse span is 1/8 and a cubic B-spline reaches 2 spans from its control point, so
  // nothing moves 3 coarse spans away from the stroke
  for (double u = 0.0; u <= 1.0; u += 0.05)
  {
    EXPECT_EQ(sculpted.Evaluate(u, 0.1), flat.Evaluate(u, 0.1)) << u;
    EXPECT_EQ(sculpted.Evaluate(u, 0.9), flat.Evaluate(u, 0.9)) << u;
  }
  // a coarser level bends a wider swath
  options.Coarsening = 1;
  const double narrow = HalfWidth(SculptAlongStroke(flat, stroke, lift, options));
  options.Coarsening = 3;
  const double wide = HalfWidth(SculptAlongStroke(flat, stroke, lift, options));
  EXPECT_GT(wide, 1.5 * narrow);
}

TEST(StrokeSculpt, TheDetailKeepsItsHeightOverTheSculptedBase)
{
  const std::vector<synthetic::Bump> bumps = { { 0.45, 0.55, 0.06, 0.01 },
    { 0.7, 0.06, 0.05, 0.01 } };
  const auto patch = synthetic::MakeBumpyGrid(80, bumps);
  MultilevelFitOptions fitOptions;
  fitOptions.NumberOfLevels = 4;
  fitOptions.InitialSpansU = fitOptions.InitialSpansV = 2;
  const auto fit = FitMultilevelBSpline(patch.UV, patch.Points, {}, fitOptions);
  const auto detail = ExtractDetail(fit.Lattice, patch.UV, patch.Points, patch.Normals, {});
  StrokeOptions options;
  options.Coarsening = 1;
  const BSplineLattice sculpted =
    SculptAlongStroke(fit.Lattice, { Vector2(0.2, 0.5), Vector2(0.8, 0.5) },
      { Vector3(0, 0, 0.08), Vector3(0, 0, 0.08) }, options);
  DetailMapping mapping(detail.UV, detail.Detail, detail.NormalCoefficients);
  Points3 before, after;
  mapping.Map(fit.Lattice, 1.0, before, nullptr);
  mapping.Map(sculpted, 1.0, after, nullptr);
  for (const auto& bump : bumps)
  {
    double heightBefore = 0.0, heightAfter = 0.0;
    bool moved = false;
    for (std::size_t i = 0; i < patch.Points.size(); ++i)
    {
      if ((patch.UV[i] - Vector2(bump.X, bump.Y)).norm() > bump.Radius)
      {
        continue;
      }
      const Vector2& q = detail.UV[i];
      const SurfaceSample base0 = fit.Lattice.Sample(q.x(), q.y());
      const SurfaceSample base1 = sculpted.Sample(q.x(), q.y());
      heightBefore = std::max(heightBefore, (before[i] - base0.Position).dot(base0.Normal()));
      heightAfter = std::max(heightAfter, (after[i] - base1.Position).dot(base1.Normal()));
      moved = moved || (after[i] - before[i]).norm() > 1e-6;
    }
    EXPECT_NEAR(heightAfter, heightBefore, 0.02 * heightBefore) << bump.X << "," << bump.Y;
    // the bump on the stroke rode up; the one far from it stayed
    EXPECT_EQ(moved, bump.Y > 0.3) << bump.X << "," << bump.Y;
  }
}

TEST(StrokeSculpt, RejectsBadStrokes)
{
  const BSplineLattice flat = synthetic::PlaneLattice(16);
  StrokeOptions options;
  EXPECT_THROW(
    SculptAlongStroke(flat, { Vector2(0.5, 0.5) }, { Vector3(0, 0, 1) }, options), std::exception);
  EXPECT_THROW(SculptAlongStroke(flat, { Vector2(0.5, 0.5), Vector2(0.5, 0.5) },
                 { Vector3(0, 0, 1), Vector3(0, 0, 1) }, options),
    std::exception); // zero length
  EXPECT_THROW(SculptAlongStroke(flat, { Vector2(0.5, 0.5), Vector2(1.5, 0.5) },
                 { Vector3(0, 0, 1), Vector3(0, 0, 1) }, options),
    std::exception);      // off the domain
  options.Coarsening = 5; // 16 spans cannot be halved 5 times
  EXPECT_THROW(SculptAlongStroke(flat, { Vector2(0.2, 0.5), Vector2(0.8, 0.5) },
                 { Vector3(0, 0, 1), Vector3(0, 0, 1) }, options),
    std::exception);
}
