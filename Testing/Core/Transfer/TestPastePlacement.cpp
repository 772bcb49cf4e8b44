#include "Error.h"
#include "PastePlacement.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

using namespace pointdetail;

namespace
{
// an uneven loop (radii 1 to 1.6) in the plane through `center` with normal `normal`
Points3 TiltedRim(const Vector3& center, const Vector3& normal)
{
  const Vector3 n = normal.normalized();
  const Vector3 a = n.unitOrthogonal(), b = n.cross(a);
  Points3 rim;
  for (int k = 0; k < 40; ++k)
  {
    const double t = 2 * M_PI * k / 40, r = 1.3 + 0.3 * std::cos(3 * t);
    rim.push_back(center + r * (std::cos(t) * a + std::sin(t) * b));
  }
  return rim;
}

Vector3 Centroid(const Points3& points)
{
  Vector3 c = Vector3::Zero();
  for (const Vector3& p : points)
  {
    c += p;
  }
  return c / static_cast<double>(points.size());
}

const Vector3 Center(2.0, -1.0, 0.5);
const Vector3 RimNormal = Vector3(1.0, 2.0, 2.0).normalized();
const Vector3 At(-3.0, 4.0, 1.0);
const Vector3 AtNormal(0.0, -3.0, 4.0); // not of unit length: the placement normalizes it
} // namespace

TEST(PastePlacement, LaysTheRimOnTheTangentPlaneAtThePointScaledAboutIt)
{
  const Points3 rim = TiltedRim(Center, RimNormal);
  const PastePlacement placement = PlacePatch(rim, RimNormal, At, AtNormal, 30.0, 2.5);
  EXPECT_LT((placement.Point(Centroid(rim)) - At).norm(), 1e-12);
  for (const Vector3& r : rim)
  {
    const Vector3 placed = placement.Point(r);
    EXPECT_NEAR((placed - At).dot(AtNormal.normalized()), 0.0, 1e-12);
    EXPECT_NEAR((placed - At).norm(), 2.5 * (r - Center).norm(), 1e-12);
  }
  EXPECT_LT(
    (placement.Rotation.transpose() * placement.Rotation - Eigen::Matrix3d::Identity()).norm(),
    1e-12);
  EXPECT_NEAR(placement.Rotation.determinant(), 1.0, 1e-12); // a motion, no mirror
}

TEST(PastePlacement, TurnsTheSideThePatchFacesToTheTargetsNormal)
{
  const Points3 rim = TiltedRim(Center, RimNormal);
  for (const double side : { 1.0, -1.0 })
  {
    // a few normals leaning away from the rim's: their sum decides the side
    const Vector3 facing = side * (3.0 * RimNormal + RimNormal.unitOrthogonal());
    const PastePlacement placement = PlacePatch(rim, facing, At, AtNormal, 0.0, 1.0);
    EXPECT_LT((placement.Normal(side * RimNormal) - AtNormal.normalized()).norm(), 1e-12)
      << "facing side " << side;
    // a point the patch bulges to on its facing side ends up above the target surface
    const Vector3 bulge = Center + side * 0.5 * RimNormal;
    EXPECT_NEAR((placement.Point(bulge) - At).dot(AtNormal.normalized()), 0.5, 1e-12);
  }
}

TEST(PastePlacement, TurnsByTheAngleRightHandedlyAboutTheNormal)
{
  const Points3 rim = TiltedRim(Center, RimNormal);
  const PastePlacement straight = PlacePatch(rim, RimNormal, At, AtNormal, 0.0, 1.0);
  const PastePlacement turned = PlacePatch(rim, RimNormal, At, AtNormal, 30.0, 1.0);
  const Vector3 n = AtNormal.normalized();
  for (const Vector3& r : { rim[0], rim[7], rim[23] })
  {
    const Vector3 a = straight.Point(r) - At, b = turned.Point(r) - At;
    const double angle = std::atan2(a.cross(b).dot(n), a.dot(b));
    EXPECT_NEAR(angle * 180.0 / M_PI, 30.0, 1e-9);
  }
}

TEST(PastePlacement, RefusesWhatHasNoPlacement)
{
  const Points3 rim = TiltedRim(Center, RimNormal);
  EXPECT_THROW(PlacePatch(rim, RimNormal, At, AtNormal, 0.0, 0.0), Error);
  EXPECT_THROW(PlacePatch(rim, RimNormal, At, AtNormal, 0.0, -1.0), Error);
  EXPECT_THROW(PlacePatch(rim, RimNormal, At, Vector3::Zero(), 0.0, 1.0), Error);
  Points3 line;
  for (int k = 0; k < 10; ++k)
  {
    line.push_back(Center + k * RimNormal);
  }
  EXPECT_THROW(PlacePatch(line, RimNormal, At, AtNormal, 0.0, 1.0), Error);
  EXPECT_THROW(PlacePatch({ rim[0], rim[1] }, RimNormal, At, AtNormal, 0.0, 1.0), Error);
}
