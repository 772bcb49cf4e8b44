#include "DetailExtraction.h"
#include "DetailMapping.h"
#include "HandleStretch.h"
#include "MultilevelBSplineFit.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

using namespace pointdetail;

class HandleStretchAtLevel : public ::testing::TestWithParam<int>
{
};

TEST_P(HandleStretchAtLevel, TheHandleMovesAsAskedTheDetailRidesAndNothingOutside)
{
  const std::vector<synthetic::Bump> bumps = { { 0.5, 0.5, 0.04, 0.01 } };
  const auto patch = synthetic::MakeBumpyGrid(100, bumps, 0.0);
  MultilevelFitOptions fitOptions;
  fitOptions.NumberOfLevels = 3;
  fitOptions.InitialSpansU = fitOptions.InitialSpansV = 4;
  const auto fit = FitMultilevelBSpline(patch.UV, patch.Points, {}, fitOptions);
  const auto detail = ExtractDetail(fit.Lattice, patch.UV, patch.Points, patch.Normals, {});
  StretchOptions options;
  options.Handle = Vector2(0.5, 0.5);
  options.Radius = 0.3;
  options.Coarsening = GetParam();
  const Vector3 move(0.0, 0.0, 0.2);
  const BSplineLattice stretched = StretchAtHandle(fit.Lattice, options, move);
  // the handle moved by the vector (the inner region translates rigidly)
  EXPECT_LT((stretched.Evaluate(0.5, 0.5) - fit.Lattice.Evaluate(0.5, 0.5) - move).norm(),
    1e-3 * move.norm());
  DetailMapping mapping(detail.UV, detail.Detail, detail.NormalCoefficients);
  Points3 before, after;
  mapping.Map(fit.Lattice, 1.0, before, nullptr);
  mapping.Map(stretched, 1.0, after, nullptr);
  double top = 0.0, was = 0.0;
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    if ((patch.UV[i] - Vector2(0.5, 0.5)).norm() < 0.04)
    {
      top = std::max(top, after[i].z());
      was = std::max(was, before[i].z());
    }
    // outside the radius plus the B-spline support (2 spans of the level edited, each way;
    // the base lattice has 16 x 16 spans) nothing moves
    const double span = (1 << options.Coarsening) / 16.0;
    if ((patch.Points[i].head<2>() - Vector2(0.5, 0.5)).norm() >
      options.Radius + 2.0 * std::sqrt(2.0) * span)
    {
      ASSERT_LT((after[i] - before[i]).norm(), 1e-12);
    }
  }
  EXPECT_NEAR(top - 0.2, was, 0.02 * 0.01); // the bump rode up with its height kept
}

// levels fine enough for the falloff band (0.7 x 0.3): on a coarser one the translation blurs
// across the bump and tilts it
INSTANTIATE_TEST_SUITE_P(Levels, HandleStretchAtLevel, ::testing::Values(0, 1));

TEST(HandleStretch, APathDragsTheHandleStepByStep)
{
  const BSplineLattice flat = synthetic::PlaneLattice(16);
  StretchOptions options;
  options.Radius = 0.3;
  const Points3 path = { Vector3(0.5, 0.5, 0), Vector3(0.5, 0.5, 0.1), Vector3(0.5, 0.5, 0.2) };
  const BSplineLattice dragged = StretchAlongPath(flat, options, path);
  EXPECT_NEAR(dragged.Evaluate(0.5, 0.5).z(), 0.2, 2e-3);
  EXPECT_THROW(StretchAlongPath(flat, options, { Vector3(0, 0, 0) }), std::exception);
  options.Handle = Vector2(2, 0.5);
  EXPECT_THROW(StretchAtHandle(flat, options, Vector3(0, 0, 1)), std::exception);
  options.Handle = Vector2(0.5, 0.5);
  options.Radius = -1;
  EXPECT_THROW(StretchAtHandle(flat, options, Vector3(0, 0, 1)), std::exception);
}
