// Stage 1: geodesic patch selection with an ordered boundary loop.
#include "Error.h"
#include "GeodesicPatchSelection.h"
#include "SyntheticPatches.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>

using namespace pointdetail;

namespace
{

constexpr double Pi = 3.14159265358979323846;

// Evenly spread points on a sphere (Fibonacci spiral), with their outward normals.
Points3 MakeSphere(std::size_t count, double radius)
{
  Points3 points;
  const double golden = Pi * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < count; ++i)
  {
    const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(count);
    const double r = std::sqrt(1.0 - z * z);
    const double phi = golden * static_cast<double>(i);
    points.emplace_back(radius * r * std::cos(phi), radius * r * std::sin(phi), radius * z);
  }
  return points;
}

// The message of the Error the selection throws, or "" when it succeeds.
std::string FailureOf(
  const Points3& points, const Points3& normals, const PatchSelectionOptions& options)
{
  try
  {
    SelectGeodesicPatch(points, normals, options);
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}

// A tube of `radius` along y, rows of `around` points a spacing apart up to `length`, each row
// turned by half a step: row j holds points j * around to (j + 1) * around - 1.
Points3 TubeRows(double radius, int around, double length)
{
  Points3 points;
  const double step = 2 * Pi * radius / around;
  for (int j = 0; j * step < length; ++j)
  {
    for (int i = 0; i < around; ++i)
    {
      const double a = 2 * Pi * (i + 0.5 * (j % 2)) / around;
      points.emplace_back(radius * std::cos(a), j * step, radius * std::sin(a));
    }
  }
  return points;
}

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

// On a tube of radius 0.1 seeded at (0.1, 1, 0): a disk of 0.2 is selected, one of 0.5 (over
// pi * 0.1, half round) meets itself on the far side and is refused; that refusal's message
std::string RefusalOnceTheDiskWrapsTheTube(const Points3& points, PatchSelectionOptions options)
{
  options.SeedPoint = Vector3(0.1, 1.0, 0.0);
  options.Radius = 0.2;
  EXPECT_EQ(FailureOf(points, {}, options), "") << "a small disk is refused";
  options.Radius = 0.5;
  const std::string message = FailureOf(points, {}, options);
  EXPECT_TRUE(Contains(message, "not disk-like")) << message;
  return message;
}

// The structural promises every selection keeps: a closed loop of distinct patch positions,
// normals of unit length that agree along the loop, short steps.
void ExpectWellFormed(
  const Points3& points, const PatchSelection& s, double maximumStepInSpacings = 3.0)
{
  ASSERT_GE(s.PatchIds.size(), 10u);
  ASSERT_EQ(s.Normals.size(), s.PatchIds.size());
  ASSERT_EQ(s.GeodesicDistance.size(), s.PatchIds.size());
  ASSERT_EQ(s.TangentCoordinates.size(), s.PatchIds.size());
  for (std::size_t m = 1; m < s.PatchIds.size(); ++m)
  {
    ASSERT_LT(s.PatchIds[m - 1], s.PatchIds[m]);
  }
  EXPECT_NE(std::find(s.PatchIds.begin(), s.PatchIds.end(), s.SeedId), s.PatchIds.end());
  ASSERT_GE(s.BoundaryLoop.size(), 8u);
  std::set<Index> distinct(s.BoundaryLoop.begin(), s.BoundaryLoop.end());
  EXPECT_EQ(distinct.size(), s.BoundaryLoop.size());
  for (const Index b : s.BoundaryLoop)
  {
    ASSERT_GE(b, 0);
    ASSERT_LT(b, static_cast<Index>(s.PatchIds.size()));
  }
  for (const auto& n : s.Normals)
  {
    EXPECT_NEAR(n.norm(), 1.0, 1e-9);
  }
  ASSERT_GT(s.MeanSpacing, 0.0);
  double longest = 0.0;
  for (std::size_t a = 0; a < s.BoundaryLoop.size(); ++a)
  {
    const Index i = s.PatchIds[static_cast<std::size_t>(s.BoundaryLoop[a])];
    const Index j =
      s.PatchIds[static_cast<std::size_t>(s.BoundaryLoop[(a + 1) % s.BoundaryLoop.size()])];
    longest = std::max(
      longest, (points[static_cast<std::size_t>(i)] - points[static_cast<std::size_t>(j)]).norm());
  }
  EXPECT_LT(longest, maximumStepInSpacings * s.MeanSpacing);
}

// Vector area of the loop (its direction says which way the loop turns).
Vector3 LoopArea(const Points3& points, const PatchSelection& s)
{
  Vector3 area = Vector3::Zero();
  const Vector3 origin = points[static_cast<std::size_t>(s.SeedId)];
  for (std::size_t a = 0; a < s.BoundaryLoop.size(); ++a)
  {
    const Vector3 p =
      points[static_cast<std::size_t>(s.PatchIds[static_cast<std::size_t>(s.BoundaryLoop[a])])];
    const Vector3 q = points[static_cast<std::size_t>(
      s.PatchIds[static_cast<std::size_t>(s.BoundaryLoop[(a + 1) % s.BoundaryLoop.size()])])];
    area += 0.5 * (p - origin).cross(q - origin);
  }
  return area;
}

// Even-odd test of a point against the loop projected onto the xy plane.
bool InsideLoopXY(const Points3& points, const PatchSelection& s, const Vector3& q)
{
  bool inside = false;
  const std::size_t count = s.BoundaryLoop.size();
  for (std::size_t a = 0, b = count - 1; a < count; b = a++)
  {
    const Vector3& p =
      points[static_cast<std::size_t>(s.PatchIds[static_cast<std::size_t>(s.BoundaryLoop[a])])];
    const Vector3& r =
      points[static_cast<std::size_t>(s.PatchIds[static_cast<std::size_t>(s.BoundaryLoop[b])])];
    if ((p.y() > q.y()) != (r.y() > q.y()) &&
      q.x() < (r.x() - p.x()) * (q.y() - p.y()) / (r.y() - p.y()) + p.x())
    {
      inside = !inside;
    }
  }
  return inside;
}

} // namespace

TEST(GeodesicPatchSelection, PlaneDiskHoldsThePointsWithinTheRadius)
{
  const int n = 61;
  const double h = 1.0 / (n - 1);
  const Points3 points = synthetic::MakeBumpyGrid(n, {}).Points;
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(0.5, 0.5, 0.0);
  options.Radius = 0.3;
  const PatchSelection s = SelectGeodesicPatch(points, {}, options);
  ExpectWellFormed(points, s);

  const Vector3 seed = points[static_cast<std::size_t>(s.SeedId)];
  EXPECT_LT((seed - options.SeedPoint).norm(), h);
  std::vector<char> inPatch(points.size(), 0);
  for (std::size_t m = 0; m < s.PatchIds.size(); ++m)
  {
    const Vector3& p = points[static_cast<std::size_t>(s.PatchIds[m])];
    inPatch[static_cast<std::size_t>(s.PatchIds[m])] = 1;
    // a path along the graph is never shorter than the straight line
    EXPECT_LE((p - seed).norm(), options.Radius + 1e-12);
    EXPECT_GE(s.GeodesicDistance[m], (p - seed).norm() - 1e-12);
    // the any-angle shortcut keeps the graph metric close to the plane's
    if ((p - seed).norm() > 5 * h)
    {
      EXPECT_LT(s.GeodesicDistance[m], 1.04 * (p - seed).norm());
    }
    EXPECT_GT(s.Normals[m].z(), 0.99); // a horizontal sheet's estimated normals point up
  }
  std::size_t missing = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    missing += !inPatch[i] && (points[i] - seed).norm() < options.Radius - h;
  }
  EXPECT_EQ(missing, 0u);

  // the loop runs round the rim once, counter-clockwise seen from +z: every step turns left
  // around the seed, and the turns add up to one full turn
  double turned = 0.0;
  for (std::size_t a = 0; a < s.BoundaryLoop.size(); ++a)
  {
    const Vector3& p =
      points[static_cast<std::size_t>(s.PatchIds[static_cast<std::size_t>(s.BoundaryLoop[a])])];
    const Vector3& q = points[static_cast<std::size_t>(
      s.PatchIds[static_cast<std::size_t>(s.BoundaryLoop[(a + 1) % s.BoundaryLoop.size()])])];
    EXPECT_GT((p - seed).norm(), options.Radius - 2 * h);
    const double step = std::remainder(std::atan2(q.y() - seed.y(), q.x() - seed.x()) -
        std::atan2(p.y() - seed.y(), p.x() - seed.x()),
      2 * Pi);
    EXPECT_GT(step, 0.0);
    turned += step;
  }
  EXPECT_NEAR(turned, 2 * Pi, 1e-9);
  EXPECT_GT(LoopArea(points, s).z(), 0.0);
  EXPECT_NEAR(LoopArea(points, s).z(), Pi * options.Radius * options.Radius,
    0.1 * Pi * options.Radius * options.Radius);

  // the loop bounds the patch
  for (std::size_t m = 0; m < s.PatchIds.size(); ++m)
  {
    if (std::find(s.BoundaryLoop.begin(), s.BoundaryLoop.end(), static_cast<Index>(m)) ==
      s.BoundaryLoop.end())
    {
      EXPECT_TRUE(InsideLoopXY(points, s, points[static_cast<std::size_t>(s.PatchIds[m])])) << m;
    }
  }
}

TEST(GeodesicPatchSelection, SeedOnTheEdgeOfTheScan)
{
  // the seed sits on the border of the sampled sheet: the patch is a half disk, its loop runs
  // along the border
  const int n = 61;
  const double h = 1.0 / (n - 1);
  const Points3 points = synthetic::MakeBumpyGrid(n, {}).Points;
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(0.0, 0.5, 0.0);
  options.Radius = 0.3;
  const PatchSelection s = SelectGeodesicPatch(points, {}, options);
  ExpectWellFormed(points, s);
  std::size_t onBorder = 0;
  for (const Index b : s.BoundaryLoop)
  {
    onBorder +=
      points[static_cast<std::size_t>(s.PatchIds[static_cast<std::size_t>(b)])].x() < 0.5 * h;
  }
  EXPECT_GT(onBorder, 0.6 * 2 * options.Radius / h * 0.5);
  EXPECT_GT(LoopArea(points, s).z(), 0.0);
  EXPECT_NEAR(LoopArea(points, s).z(), 0.5 * Pi * 0.09, 0.1 * 0.5 * Pi * 0.09);
}

TEST(GeodesicPatchSelection, SphereCap)
{
  const std::size_t count = 20000;
  const Points3 points = MakeSphere(count, 1.0);
  const double h = std::sqrt(4 * Pi / count);
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(0.0, 0.0, 1.2); // off the surface: the nearest point is the seed
  options.Radius = 1.0;
  const PatchSelection s = SelectGeodesicPatch(points, {}, options);
  ExpectWellFormed(points, s);
  const Vector3 seed = points[static_cast<std::size_t>(s.SeedId)];
  EXPECT_GT(seed.z(), 1.0 - h);
  std::vector<char> inPatch(points.size(), 0);
  for (std::size_t m = 0; m < s.PatchIds.size(); ++m)
  {
    const Vector3& p = points[static_cast<std::size_t>(s.PatchIds[m])];
    inPatch[static_cast<std::size_t>(s.PatchIds[m])] = 1;
    const double geodesic = std::acos(std::clamp(p.dot(seed), -1.0, 1.0));
    EXPECT_LE(geodesic, options.Radius + 0.25 * h);
    if (geodesic > 5 * h)
    {
      EXPECT_NEAR(s.GeodesicDistance[m], geodesic, 0.03 * geodesic);
    }
    EXPECT_GT(s.Normals[m].dot(p), 0.99); // estimated normals point outwards
  }
  std::size_t missing = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    missing +=
      !inPatch[i] && std::acos(std::clamp(points[i].dot(seed), -1.0, 1.0)) < options.Radius - h;
  }
  EXPECT_EQ(missing, 0u);
  // counter-clockwise seen from outside
  EXPECT_GT(LoopArea(points, s).dot(seed), 0.0);
  for (const Index b : s.BoundaryLoop)
  {
    const Vector3& p = points[static_cast<std::size_t>(s.PatchIds[static_cast<std::size_t>(b)])];
    EXPECT_GT(std::acos(std::clamp(p.dot(seed), -1.0, 1.0)), options.Radius - 2 * h);
  }
}

TEST(GeodesicPatchSelection, BumpyPlaneWithALargeRadius)
{
  // bumps deflect the shortest paths: geodesic polar angles would leave sectors of the rim
  // empty behind them, the selection must still close its loop round the whole rim
  const int n = 200;
  const double h = 1.0 / (n - 1);
  const Points3 points =
    synthetic::MakeBumpyGrid(n, { { 0.3, 0.3, 0.1, 0.02 }, { 0.6, 0.6, 0.2, -0.03 } }, 0.4).Points;
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(0.5, 0.5, 0.0);
  options.Radius = 0.45;
  const PatchSelection s = SelectGeodesicPatch(points, {}, options);
  ExpectWellFormed(points, s);
  std::vector<char> inPatch(points.size(), 0);
  for (const Index id : s.PatchIds)
  {
    inPatch[static_cast<std::size_t>(id)] = 1;
  }
  const Vector3 seed = points[static_cast<std::size_t>(s.SeedId)];
  std::size_t missing = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    // the bumps lengthen the geodesics by up to a few percent over the flat distance
    missing += !inPatch[i] && (points[i] - seed).norm() < 0.95 * options.Radius - h;
  }
  EXPECT_EQ(missing, 0u);
  // a sheet's estimated normals point up, whatever its heights
  for (const auto& normal : s.Normals)
  {
    EXPECT_GT(normal.z(), 0.5);
  }
  EXPECT_GT(LoopArea(points, s).z(), 0.0);
}

TEST(GeodesicPatchSelection, CapBeyondAHemisphere)
{
  // too curved to project onto a plane: the loop is ordered in the exponential map
  const std::size_t count = 20000;
  const Points3 points = MakeSphere(count, 1.0);
  const double h = std::sqrt(4 * Pi / count);
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(0.0, 0.0, 1.0);
  options.Radius = 2.4;
  const PatchSelection s = SelectGeodesicPatch(points, {}, options);
  ExpectWellFormed(points, s);
  const Vector3 seed = points[static_cast<std::size_t>(s.SeedId)];
  std::vector<char> inPatch(points.size(), 0);
  for (const Index id : s.PatchIds)
  {
    inPatch[static_cast<std::size_t>(id)] = 1;
  }
  std::size_t missing = 0;
  std::size_t extra = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const double geodesic = std::acos(std::clamp(points[i].dot(seed), -1.0, 1.0));
    missing += !inPatch[i] && geodesic < options.Radius - h;
    extra += inPatch[i] && geodesic > options.Radius + 0.25 * h;
  }
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(extra, 0u);
  for (const Index b : s.BoundaryLoop)
  {
    const Vector3& p = points[static_cast<std::size_t>(s.PatchIds[static_cast<std::size_t>(b)])];
    EXPECT_GT(std::acos(std::clamp(p.dot(seed), -1.0, 1.0)), options.Radius - 2 * h);
  }
  // counter-clockwise round the outward normals: the loop's vector area is the cap's, +z
  const double capArea = Pi * std::pow(std::sin(options.Radius), 2);
  EXPECT_NEAR(LoopArea(points, s).z(), capArea, 0.1 * capArea);
}

TEST(GeodesicPatchSelection, GivenNormalsKeepTheirSide)
{
  const Points3 points = MakeSphere(8000, 1.0);
  // inward normals, and a copy with random signs: both come out inward like the seed's
  Points3 inward(points.size());
  Points3 mixed(points.size());
  std::mt19937 random(3);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    inward[i] = -points[i];
    mixed[i] = (random() % 2 ? 1.0 : -1.0) * points[i];
  }
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(1.0, 0.0, 0.0);
  options.Radius = 0.8;
  const PatchSelection s = SelectGeodesicPatch(points, inward, options);
  ExpectWellFormed(points, s);
  const Vector3 seed = points[static_cast<std::size_t>(s.SeedId)];
  for (std::size_t m = 0; m < s.PatchIds.size(); ++m)
  {
    EXPECT_LT(s.Normals[m].dot(points[static_cast<std::size_t>(s.PatchIds[m])]), -0.99);
  }
  EXPECT_LT(LoopArea(points, s).dot(seed), 0.0); // counter-clockwise seen from inside

  mixed[static_cast<std::size_t>(s.SeedId)] = inward[static_cast<std::size_t>(s.SeedId)];
  const PatchSelection t = SelectGeodesicPatch(points, mixed, options);
  EXPECT_EQ(t.PatchIds, s.PatchIds);
  for (std::size_t m = 0; m < t.PatchIds.size(); ++m)
  {
    EXPECT_LT(t.Normals[m].dot(points[static_cast<std::size_t>(t.PatchIds[m])]), -0.99);
  }
}

TEST(GeodesicPatchSelection, WholeSphereIsNotDiskLike)
{
  const Points3 points = MakeSphere(5000, 1.0);
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(0.0, 0.0, 1.0);
  options.Radius = 1.3 * Pi; // beyond the antipode, even along the graph
  const std::string message = FailureOf(points, {}, options);
  EXPECT_TRUE(Contains(message, "not disk-like")) << message;
  EXPECT_TRUE(Contains(message, "closed")) << message;
}

TEST(GeodesicPatchSelection, DiskWrappingAroundACylinderIsNotDiskLike)
{
  // a thin tube: a geodesic radius beyond half its circumference meets itself on the far side
  RefusalOnceTheDiskWrapsTheTube(TubeRows(0.1, 40, 2.0), {});
}

TEST(GeodesicPatchSelection, MarkedPoints)
{
  const int n = 61;
  const double h = 1.0 / (n - 1);
  const Points3 points = synthetic::MakeBumpyGrid(n, {}).Points;
  PatchSelectionOptions options;
  options.Marked.assign(points.size(), 0);
  std::size_t marked = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (std::abs(points[i].x() - 0.4) < 0.25 && std::abs(points[i].y() - 0.55) < 0.2)
    {
      options.Marked[i] = 1;
      ++marked;
    }
  }
  const PatchSelection s = SelectGeodesicPatch(points, {}, options);
  ExpectWellFormed(points, s);
  for (const Index id : s.PatchIds)
  {
    EXPECT_TRUE(options.Marked[static_cast<std::size_t>(id)]);
  }
  EXPECT_GT(s.PatchIds.size(), 0.95 * marked);
  // the seed is the marked point farthest from the rim: on the rectangle's medial segment
  const Vector3 seed = points[static_cast<std::size_t>(s.SeedId)];
  EXPECT_NEAR(seed.y(), 0.55, 2 * h);
  EXPECT_NEAR(seed.x(), 0.4, 0.05 + 2 * h);
  EXPECT_GT(LoopArea(points, s).z(), 0.0);
  EXPECT_NEAR(LoopArea(points, s).z(), 0.5 * 0.4, 0.1 * 0.5 * 0.4);
  for (const Index b : s.BoundaryLoop)
  {
    const Vector3& p = points[static_cast<std::size_t>(s.PatchIds[static_cast<std::size_t>(b)])];
    const double inset = std::min(0.25 - std::abs(p.x() - 0.4), 0.2 - std::abs(p.y() - 0.55));
    EXPECT_LT(inset, 2 * h);
  }

  // nothing marked, everything on a closed surface marked, two separate pieces marked
  PatchSelectionOptions none;
  none.Marked.assign(points.size(), 0);
  EXPECT_TRUE(Contains(FailureOf(points, {}, none), "no point is marked"));
  const Points3 sphere = MakeSphere(3000, 1.0);
  PatchSelectionOptions all;
  all.Marked.assign(sphere.size(), 1);
  const std::string closed = FailureOf(sphere, {}, all);
  EXPECT_TRUE(Contains(closed, "not disk-like")) << closed;
  PatchSelectionOptions two;
  two.Marked.assign(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    two.Marked[i] = (points[i] - Vector3(0.2, 0.2, 0)).norm() < 0.1 ||
      (points[i] - Vector3(0.8, 0.8, 0)).norm() < 0.1;
  }
  const std::string pieces = FailureOf(points, {}, two);
  EXPECT_TRUE(Contains(pieces, "connected")) << pieces;
}

TEST(GeodesicPatchSelection, CoincidentPointsAreMergedAndAllReturned)
{
  // every point three times, as a mesh read with a point per triangle corner: the copies would
  // fill each other's neighbour lists and cut the graph into pieces
  const Points3 grid = synthetic::MakeBumpyGrid(40, {}).Points;
  Points3 points;
  for (int copy = 0; copy < 3; ++copy)
  {
    points.insert(points.end(), grid.begin(), grid.end());
  }
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(0.5, 0.5, 0.0);
  options.Radius = 0.3;
  const PatchSelection single = SelectGeodesicPatch(grid, {}, options);
  const PatchSelection s = SelectGeodesicPatch(points, {}, options);
  ExpectWellFormed(points, s);
  ASSERT_EQ(s.PatchIds.size(), 3 * single.PatchIds.size());
  for (std::size_t m = 0; m < single.PatchIds.size(); ++m)
  {
    for (int copy = 0; copy < 3; ++copy)
    {
      EXPECT_EQ(s.PatchIds[m + static_cast<std::size_t>(copy) * single.PatchIds.size()],
        single.PatchIds[m] + copy * static_cast<Index>(grid.size()));
    }
  }
  // the loop runs through the first copies, as in the cloud without copies
  ASSERT_EQ(s.BoundaryLoop, single.BoundaryLoop);
}

TEST(GeodesicPatchSelection, BadInputFailsWithAClearError)
{
  PatchSelectionOptions options;
  options.Radius = 0.3;
  EXPECT_TRUE(Contains(FailureOf({}, {}, options), "at least 10 points"));
  EXPECT_TRUE(Contains(FailureOf({ Vector3(1, 2, 3) }, {}, options), "at least 10 points"));

  const Points3 grid = synthetic::MakeBumpyGrid(20, {}).Points;
  options.SeedPoint = Vector3(0.5, 0.5, 0);
  for (const double radius : { 0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
         std::numeric_limits<double>::infinity() })
  {
    options.Radius = radius;
    EXPECT_TRUE(Contains(FailureOf(grid, {}, options), "radius must be positive")) << radius;
  }
  options.Radius = 0.3;
  EXPECT_EQ(FailureOf(grid, {}, options), "");

  // a radius below the spacing leaves the seed alone (a seed on a point of the grid)
  options.Radius = 0.01;
  options.SeedPoint = grid[210];
  const std::string alone = FailureOf(grid, {}, options);
  EXPECT_TRUE(Contains(alone, "increase the radius")) << alone;
  // a seed farther from the model than the radius is not taken to its nearest point
  options.SeedPoint = Vector3(0.5, 0.5, 0.2);
  options.Radius = 0.15;
  const std::string off = FailureOf(grid, {}, options);
  EXPECT_TRUE(Contains(off, "put the seed on the model")) << off;
  options.SeedPoint = Vector3(0.5, 0.5, 0);
  options.Radius = 0.3;

  Points3 nan = grid;
  nan[7].z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(Contains(FailureOf(nan, {}, options), "NaN"));
  EXPECT_TRUE(Contains(FailureOf(grid, Points3(3, Vector3::UnitZ()), options), "normals for"));
  options.NumberOfNeighbors = 2;
  EXPECT_TRUE(Contains(FailureOf(grid, {}, options), "neighbours"));
  options.NumberOfNeighbors = 10;

  const Points3 coincident(50, Vector3(0.5, 0.5, 0.0));
  const std::string same = FailureOf(coincident, {}, options);
  EXPECT_TRUE(Contains(same, "coincide")) << same;
  Points3 line;
  for (int i = 0; i < 100; ++i)
  {
    line.emplace_back(0.01 * i, 0.02 * i, 0.5);
  }
  options.SeedPoint = Vector3(0.5, 1.0, 0.5);
  const std::string collinear = FailureOf(line, {}, options);
  EXPECT_TRUE(Contains(collinear, "collinear")) << collinear;
}

TEST(GeodesicPatchSelection, ReportsProgress)
{
  const Points3 points = synthetic::MakeBumpyGrid(40, {}).Points;
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(0.5, 0.5, 0);
  options.Radius = 0.3;
  std::vector<double> reported;
  SelectGeodesicPatch(points, {}, options, [&](double f) { reported.push_back(f); });
  ASSERT_GE(reported.size(), 3u);
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_DOUBLE_EQ(reported.back(), 1.0);
  // a progress callback that throws Cancelled stops the selection
  EXPECT_THROW(SelectGeodesicPatch(points, {}, options,
                 [](double f) {
                   if (f > 0.3)
                   {
                     throw Cancelled();
                   }
                 }),
    Cancelled);
}

TEST(GeodesicPatchSelection, APatchWithAHoleIsRefused)
{
  // a sampled plane with a round hole of radius 0.08 at (0.5, 0.5): a disk of radius 0.3 around
  // a point beside the hole holds it, an annulus the rectangle cannot take
  Points3 points;
  for (const auto& p : synthetic::MakeBumpyGrid(81, {}).Points)
  {
    if ((p.head<2>() - Vector2(0.5, 0.5)).norm() > 0.08)
    {
      points.push_back(p);
    }
  }
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(0.4, 0.5, 0.0);
  options.Radius = 0.3;
  const std::string message = FailureOf(points, {}, options);
  EXPECT_NE(message.find("hole"), std::string::npos) << message;
  // beside the hole, not round it, the same surface gives a patch
  options.SeedPoint = Vector3(0.2, 0.2, 0.0);
  options.Radius = 0.12;
  EXPECT_EQ(FailureOf(points, {}, options), "");
}

TEST(GeodesicPatchSelection, AMeshPatchFollowsItsFacesWhereTheNeighborsSeeNoSurface)
{
  // a grid ten times denser along y than along x, triangulated: the 10 nearest neighbours of
  // every point lie in its own column, so the points alone are a bundle of lines; the faces
  // join the columns into a plane
  const int nx = 24, ny = 240;
  Points3 points;
  for (int i = 0; i < nx; ++i)
  {
    for (int j = 0; j < ny; ++j)
    {
      points.emplace_back(i * 1.0, j * 0.1, 0.0);
    }
  }
  std::vector<std::array<Index, 3>> faces;
  auto at = [&](int i, int j) { return static_cast<Index>(i * ny + j); };
  for (int i = 0; i + 1 < nx; ++i)
  {
    for (int j = 0; j + 1 < ny; ++j)
    {
      faces.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1) });
      faces.push_back({ at(i, j), at(i + 1, j + 1), at(i, j + 1) });
    }
  }
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(12.0, 12.0, 0.0);
  options.Radius = 6.0;
  EXPECT_THROW(SelectGeodesicPatch(points, {}, options), Error) << "the points alone make a patch";

  options.Faces = faces;
  const PatchSelection patch = SelectGeodesicPatch(points, {}, options);
  ASSERT_GE(patch.BoundaryLoop.size(), 20u);
  EXPECT_FALSE(patch.Faces.empty());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Index id : patch.PatchIds)
  {
    const Vector3& p = points[static_cast<std::size_t>(id)];
    EXPECT_LE((p - options.SeedPoint).norm(), options.Radius + 1e-9);
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
  }
  EXPECT_GE(hi - lo, 10.0) << "the patch keeps to a few columns";
  // every loop point is on the boundary of the patch's faces: each has a face with it and
  // the next loop point as an edge
  for (std::size_t k = 0; k < patch.BoundaryLoop.size(); ++k)
  {
    const Index a = patch.FaceVertex[static_cast<std::size_t>(patch.BoundaryLoop[k])];
    const Index b = patch.FaceVertex[static_cast<std::size_t>(
      patch.BoundaryLoop[(k + 1) % patch.BoundaryLoop.size()])];
    const bool edge =
      std::any_of(patch.Faces.begin(), patch.Faces.end(), [&](const std::array<Index, 3>& f) {
        return std::count(f.begin(), f.end(), a) + std::count(f.begin(), f.end(), b) == 2;
      });
    EXPECT_TRUE(edge) << "loop step " << k;
  }
}

TEST(GeodesicPatchSelection, TheGapsOfARandomSamplingAreNoHoles)
{
  // 100,000 points uniformly at random on a square: their widest gaps, some two spacings across,
  // are ringed by points on an edge of their neighbourhoods, but they are no boundary of the
  // surface
  std::mt19937 random(13);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  Points3 points(100000);
  for (auto& p : points)
  {
    p = Vector3(coordinate(random), coordinate(random), 0.0);
  }
  PatchSelectionOptions options;
  options.SeedPoint = Vector3::Zero();
  options.Radius = 0.6;
  EXPECT_EQ(FailureOf(points, {}, options), "");
}

TEST(GeodesicPatchSelection, ACloudFollowsTheSurfaceThroughItsPointsNotItsNeighbors)
{
  // two sheets 1.2 spacings apart, the lower one shifted by half a spacing (a thin plate, the
  // two sides of a fold): the 10 nearest neighbours of a point reach the other sheet, the
  // surface reconstructed through the points keeps them apart
  const double h = 0.02;
  Points3 points;
  for (int sheet = 0; sheet < 2; ++sheet)
  {
    for (int j = 0; j < 50; ++j)
    {
      for (int i = 0; i < 50; ++i)
      {
        const double shift = sheet == 0 ? 0.0 : 0.5 * h;
        const double x = i * h + shift, y = j * h + shift;
        points.emplace_back(
          x, y, sheet == 0 ? 0.05 * std::sin(3.0 * x) : -1.2 * h + 0.05 * std::sin(3.0 * x));
      }
    }
  }
  PatchSelectionOptions options;
  options.SeedPoint = Vector3(0.5, 0.5, 0.05 * std::sin(1.5));
  options.Radius = 0.3;
  PatchSelection patch;
  ASSERT_NO_THROW(patch = SelectGeodesicPatch(points, {}, options));
  EXPECT_TRUE(patch.SurfaceReconstructed);
  ASSERT_GT(patch.PatchIds.size(), 500u);
  for (const Index id : patch.PatchIds)
  {
    EXPECT_LT(id, 2500) << "a point of the other sheet";
  }
  EXPECT_FALSE(patch.Faces.empty());
  ExpectWellFormed(points, patch);

  // by the neighbours alone the disk takes in both sheets: so it does when its ball holds more
  // points than the reconstruction may take, and when the reconstruction is off
  auto otherSheet = [](const PatchSelection& p) {
    return std::count_if(p.PatchIds.begin(), p.PatchIds.end(), [](Index id) { return id >= 2500; });
  };
  options.MaximumReconstructedPoints = 500;
  PatchSelection tooMany;
  ASSERT_NO_THROW(tooMany = SelectGeodesicPatch(points, {}, options));
  EXPECT_FALSE(tooMany.SurfaceReconstructed);
  EXPECT_GT(otherSheet(tooMany), 100);
  options.MaximumReconstructedPoints = PatchSelectionOptions().MaximumReconstructedPoints;
  options.ReconstructSurface = false;
  PatchSelection byRim;
  ASSERT_NO_THROW(byRim = SelectGeodesicPatch(points, {}, options));
  EXPECT_FALSE(byRim.SurfaceReconstructed);
  EXPECT_GT(otherSheet(byRim), 100);
}

TEST(GeodesicPatchSelection, AMeshDiskWrappingAroundATubeIsNotDiskLike)
{
  // the thin tube meshed: a geodesic radius beyond half its circumference makes the faces among
  // the disk's points a band, whose second boundary the parameterization would close as a hole
  // of the scan (it did, silently)
  const double radius = 0.1;
  const int around = 40;
  const Points3 points = TubeRows(radius, around, 2.0);
  const int rows = static_cast<int>(points.size()) / around;
  PatchSelectionOptions options;
  auto at = [&](int i, int j) { return static_cast<Index>(j * around + (i % around)); };
  for (int j = 0; j + 1 < rows; ++j)
  {
    for (int i = 0; i < around; ++i)
    {
      if (j % 2 == 0)
      {
        options.Faces.push_back({ at(i, j), at(i + 1, j), at(i, j + 1) });
        options.Faces.push_back({ at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) });
      }
      else
      {
        options.Faces.push_back({ at(i, j), at(i + 1, j + 1), at(i, j + 1) });
        options.Faces.push_back({ at(i, j), at(i + 1, j), at(i + 1, j + 1) });
      }
    }
  }
  const std::string message = RefusalOnceTheDiskWrapsTheTube(points, options);
  EXPECT_TRUE(Contains(message, "wraps around")) << message;
}
