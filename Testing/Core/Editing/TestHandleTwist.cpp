#include "DetailExtraction.h"
#include "DetailMapping.h"
#include "HandleTwist.h"
#include "MultilevelBSplineFit.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pointdetail;

namespace
{
// the top of the bump nearest to `near` among mapped points
Vector3 TopNear(
  const Points3& points, const synthetic::GridPatch& patch, const Vector2& near, double radius)
{
  Vector3 best = Vector3::Constant(-1e300);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if ((patch.UV[i] - near).norm() < radius && points[i].z() > best.z())
    {
      best = points[i];
    }
  }
  return best;
}
} // namespace

class HandleTwistAtLevel : public ::testing::TestWithParam<int>
{
};

TEST_P(HandleTwistAtLevel, TurnsALineOfBumpsAtTheHandleAndNothingOutside)
{
  // a line of bumps along x through the handle (0.5, 0.5)
  const std::vector<synthetic::Bump> bumps = { { 0.44, 0.5, 0.025, 0.01 },
    { 0.5, 0.5, 0.025, 0.01 }, { 0.56, 0.5, 0.025, 0.01 } };
  const auto patch = synthetic::MakeBumpyGrid(120, bumps, 0.0);
  MultilevelFitOptions fitOptions;
  fitOptions.NumberOfLevels = 4; // 32 x 32 spans
  fitOptions.InitialSpansU = fitOptions.InitialSpansV = 4;
  const auto fit = FitMultilevelBSpline(patch.UV, patch.Points, {}, fitOptions);
  const auto detail = ExtractDetail(fit.Lattice, patch.UV, patch.Points, patch.Normals, {});
  TwistOptions options;
  options.Handle = Vector2(0.5, 0.5);
  options.Angle = M_PI / 2;
  options.Radius = 0.35;
  options.Coarsening = GetParam();
  const BSplineLattice twisted = TwistAroundHandle(fit.Lattice, options);
  DetailMapping mapping(detail.UV, detail.Detail, detail.NormalCoefficients);
  Points3 before, after;
  mapping.Map(fit.Lattice, 1.0, before, nullptr);
  mapping.Map(twisted, 1.0, after, nullptr);

  const Vector3 left = TopNear(after, patch, Vector2(0.44, 0.5), 0.02);
  const Vector3 right = TopNear(after, patch, Vector2(0.56, 0.5), 0.02);
  const Vector2 direction = (right - left).head<2>().normalized();
  // the line along x now runs along y, at the handle: turned right-handedly about the base's
  // normal (+z, that of u x v), +x to +y
  EXPECT_NEAR(direction.y(), 1.0, 1 - std::cos(5 * M_PI / 180)) << direction.transpose();
  // bumps keep their height over the (flat) base
  EXPECT_NEAR(left.z(), TopNear(before, patch, Vector2(0.44, 0.5), 0.02).z(), 0.02 * 0.01);
  // outside the region (radius plus two spans of B-spline support at the level edited) nothing
  // moves
  const double span = (1 << options.Coarsening) / 32.0;
  const double reach = options.Radius + 2.0 * std::sqrt(2.0) * span;
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    if ((patch.Points[i].head<2>() - Vector2(0.5, 0.5)).norm() > reach)
    {
      ASSERT_LT((after[i] - before[i]).norm(), 1e-12) << patch.UV[i].transpose();
    }
  }
}

// a level fine enough for the falloff band (0.7 x 0.35; the automatic choice is level 1): on a
// coarser one the angle blurs across the bumps
INSTANTIATE_TEST_SUITE_P(Levels, HandleTwistAtLevel, ::testing::Values(0, 1));

TEST(HandleTwist, RejectsAHandleOffThePatchAndBadParameters)
{
  const BSplineLattice lattice = synthetic::PlaneLattice(4);
  TwistOptions options;
  options.Angle = 1.0;
  options.Radius = 0.2;
  options.Handle = Vector2(1.5, 0.5);
  EXPECT_THROW(TwistAroundHandle(lattice, options), std::exception);
  options.Handle = Vector2(0.5, 0.5);
  options.Radius = 0.0;
  EXPECT_THROW(TwistAroundHandle(lattice, options), std::exception);
  options.Radius = 0.2;
  options.Angle = std::nan("");
  EXPECT_THROW(TwistAroundHandle(lattice, options), std::exception);
}
