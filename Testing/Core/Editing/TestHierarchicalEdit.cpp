#include "HierarchicalEdit.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

using namespace pointdetail;

TEST(HierarchicalEdit, AConstantChangeTranslatesTheSurfaceAtEveryLevel)
{
  const BSplineLattice plane = synthetic::PlaneLattice(16);
  const Vector3 move(0.1, -0.2, 0.3);
  for (int level = 0; level <= 4; ++level)
  {
    const BSplineLattice moved = EditAtLevel(plane, level, [&](const Vector3&) { return move; });
    ASSERT_TRUE(moved.SameShape(plane));
    for (double u : { 0.0, 0.3, 0.77, 1.0 })
    {
      EXPECT_LT((moved.Evaluate(u, 0.4) - plane.Evaluate(u, 0.4) - move).norm(), 1e-12) << level;
    }
  }
}

TEST(HierarchicalEdit, ACoarserLevelSpreadsALocalChangeWiderAndSmoother)
{
  const BSplineLattice plane = synthetic::PlaneLattice(16);
  // a spike of one unit near the middle
  auto spike = [](const Vector3& x) {
    return (x.head<2>() - Vector2(0.5, 0.5)).norm() < 0.05 ? Vector3(0, 0, 1) : Vector3::Zero();
  };
  double previousWidth = 0.0;
  for (int level = 0; level <= 3; ++level)
  {
    const BSplineLattice edited = EditAtLevel(plane, level, spike);
    // how far out along u the surface still rises
    double width = 0.0;
    for (double u = 0.5; u <= 1.0; u += 1.0 / 256)
    {
      if (edited.Evaluate(u, 0.5).z() > 1e-12)
      {
        width = u - 0.5;
      }
    }
    // the change reaches two spans of its level beyond the spike's control points, no further
    const double span = (1 << level) / 16.0;
    EXPECT_LE(width, 0.05 + 2.0 * span + 1e-9) << level;
    EXPECT_GT(width, previousWidth) << level;
    previousWidth = width;
  }
}

TEST(HierarchicalEdit, TheLevelMustExistInTheLattice)
{
  const BSplineLattice lattice = synthetic::PlaneLattice(12); // 12 = 4 x 3: halves twice
  EXPECT_EQ(MaximumCoarsening(lattice), 2);
  auto none = [](const Vector3&) { return Vector3::Zero(); };
  EXPECT_NO_THROW(EditAtLevel(lattice, 2, none));
  EXPECT_THROW(EditAtLevel(lattice, 3, none), std::exception);
  EXPECT_THROW(EditAtLevel(lattice, -1, none), std::exception);
}

TEST(HierarchicalEdit, TheLevelForAWidthMatchesItsSpacing)
{
  const BSplineLattice plane = synthetic::PlaneLattice(16);
  EXPECT_NEAR(SurfaceSpanLength(plane), 1.0 / 16, 1e-12);
  EXPECT_EQ(CoarseningForWidth(plane, 4.0 / 16), 0);
  EXPECT_EQ(CoarseningForWidth(plane, 4.0 / 4), 2);
  EXPECT_EQ(CoarseningForWidth(plane, 100.0), 4); // no coarser level than the lattice has
  EXPECT_THROW(CoarseningForWidth(plane, 0.0), std::exception);
}

TEST(HierarchicalEdit, ACoarseHandleDragsTheSurfaceUnderItExactly)
{
  const BSplineLattice plane =
    synthetic::GraphLattice(16, [](double x, double y) { return 0.1 * x * y; });
  for (int level = 0; level <= 3; ++level)
  {
    const auto count = CoarseHandleCount(plane, level);
    EXPECT_EQ(count[0], (16 >> level) + 3);
    const int i = count[0] / 2, j = count[1] / 2 - 1;
    const Vector3 before = CoarseHandlePosition(plane, level, i, j);
    const Vector3 move(0.01, -0.02, 0.05);
    const BSplineLattice moved = MoveCoarseHandle(plane, level, i, j, move);
    EXPECT_LT((CoarseHandlePosition(moved, level, i, j) - before - move).norm(), 1e-12) << level;
    // a coarser handle moves a wider region: the surface two fine spans beyond the next knot
    const double reach = 2.0 * (1 << level) / 16.0;
    const Vector2 knot((i - 1) * reach / 2, (j - 1) * reach / 2);
    if (knot.x() + reach < 1.0) // inside the domain (beyond it the border polynomials continue)
    {
      const double u = knot.x() + reach + 1e-9;
      EXPECT_LT((moved.Evaluate(u, knot.y()) - plane.Evaluate(u, knot.y())).norm(), 1e-12) << level;
      EXPECT_GT(
        (moved.Evaluate(u - 0.5 * reach, knot.y()) - plane.Evaluate(u - 0.5 * reach, knot.y()))
          .norm(),
        1e-4);
    }
  }
  EXPECT_THROW(MoveCoarseHandle(plane, 5, 0, 0, Vector3::Zero()), std::exception);
  EXPECT_THROW(CoarseHandlePosition(plane, 1, 99, 0), std::exception);
}

TEST(HierarchicalEdit, AnEmptyLatticeHasNoLevels)
{
  EXPECT_EQ(MaximumCoarsening(BSplineLattice()), 0);
}
