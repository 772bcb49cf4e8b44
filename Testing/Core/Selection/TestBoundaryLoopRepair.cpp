// Stage 1, patch selection: the local repair of the boundary loop, on a planted zigzag and a
// planted patch point outside the loop.
#include "BoundaryLoopRepair.h"
#include "PatchNeighborhood.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace pointdetail;
using namespace pointdetail::patch;

namespace
{

constexpr double Pi = 3.14159265358979323846;

// A flat disk sampled on rings (convex rim: no notch for the repair to fill), its outermost
// ring unselected surface around the patch.
struct RingDisk
{
  Neighborhood Hood;
  Points3 Normals;             // per active point
  std::vector<char> InPatch;   // per active point
  std::vector<LocalIndex> Rim; // the patch's outermost ring, counter-clockwise from +z
};

RingDisk MakeRingDisk(int rings)
{
  Points3 points{ Vector3::Zero() };
  std::vector<int> ringOf{ 0 };
  for (int r = 1; r <= rings + 1; ++r)
  {
    const int count = static_cast<int>(std::round(2.0 * Pi * r));
    for (int k = 0; k < count; ++k)
    {
      const double angle = 2.0 * Pi * (k + 0.5 * (r % 2)) / count;
      points.emplace_back(r * std::cos(angle), r * std::sin(angle), 0.0);
      ringOf.push_back(r);
    }
  }
  RingDisk disk;
  disk.Hood = GatherDiskNeighborhood(points, 8, Vector3::Zero(), rings + 2.0);
  const std::size_t active = disk.Hood.ActiveCount;
  disk.Normals.assign(active, Vector3::UnitZ());
  disk.InPatch.assign(active, 0);
  std::vector<std::pair<double, LocalIndex>> rim;
  for (std::size_t i = 0; i < active; ++i)
  {
    const int ring = ringOf[static_cast<std::size_t>(disk.Hood.Ids[i])];
    disk.InPatch[i] = ring <= rings;
    if (ring == rings)
    {
      const Vector3& p = disk.Hood.Points[i];
      rim.emplace_back(std::atan2(p.y(), p.x()), static_cast<LocalIndex>(i));
    }
  }
  std::sort(rim.begin(), rim.end());
  for (const auto& entry : rim)
  {
    disk.Rim.push_back(entry.second);
  }
  return disk;
}

// Even-odd test of q against the loop (in the xy plane), or on it.
bool InsideOrOnLoop(const Neighborhood& hood, const std::vector<LocalIndex>& loop, const Vector3& q)
{
  bool inside = false;
  for (std::size_t a = 0, b = loop.size() - 1; a < loop.size(); b = a++)
  {
    const Vector3& p = hood.Points[static_cast<std::size_t>(loop[a])];
    const Vector3& r = hood.Points[static_cast<std::size_t>(loop[b])];
    if ((p - q).norm() < 1e-12)
    {
      return true;
    }
    if ((p.y() > q.y()) != (r.y() > q.y()) &&
      q.x() < (r.x() - p.x()) * (q.y() - p.y()) / (r.y() - p.y()) + p.x())
    {
      inside = !inside;
    }
  }
  return inside;
}

} // namespace

TEST(BoundaryLoopRepair, CleanLoopIsLeftAlone)
{
  RingDisk disk = MakeRingDisk(6);
  std::vector<LocalIndex> loop = disk.Rim;
  const std::vector<char> inPatch = disk.InPatch;
  const LoopRepairReport report = RepairBoundaryLoop(disk.Hood, disk.Normals, loop, disk.InPatch);
  EXPECT_EQ(loop, disk.Rim);
  EXPECT_EQ(disk.InPatch, inPatch);
  EXPECT_EQ(report.Reordered + report.Demoted + report.Inserted + report.Dropped, 0);
}

TEST(BoundaryLoopRepair, MendsAPlantedZigzagAndAPointOutside)
{
  RingDisk disk = MakeRingDisk(6);
  const std::vector<LocalIndex> rim = disk.Rim;
  std::vector<LocalIndex> loop = rim;
  // the zigzag: two neighbours on the rim visited in the wrong order
  std::swap(loop[5], loop[6]);
  // the point outside: a rim point left out of the loop but kept in the patch, outside the
  // chord of its neighbours on the convex rim
  const LocalIndex left = rim[20];
  loop.erase(std::find(loop.begin(), loop.end(), left));
  const std::size_t patchSize =
    static_cast<std::size_t>(std::count(disk.InPatch.begin(), disk.InPatch.end(), 1));

  const LoopRepairReport report = RepairBoundaryLoop(disk.Hood, disk.Normals, loop, disk.InPatch);
  EXPECT_GE(report.Reordered, 1);
  EXPECT_EQ(report.Inserted, 1);
  EXPECT_EQ(report.Dropped, 0);
  // both mended as the rim runs: here that is the rim itself, up to where it starts
  ASSERT_EQ(loop.size(), rim.size());
  const auto start = std::find(loop.begin(), loop.end(), rim[0]);
  ASSERT_NE(start, loop.end());
  std::rotate(loop.begin(), start, loop.end());
  EXPECT_EQ(loop, rim);
  EXPECT_EQ(
    static_cast<std::size_t>(std::count(disk.InPatch.begin(), disk.InPatch.end(), 1)), patchSize);
}

TEST(BoundaryLoopRepair, KeepsTheLoopSimpleAndBoundingThePatch)
{
  // a zigzag of a rim point out of turn by two, and a point outside a step off the rim
  RingDisk disk = MakeRingDisk(8);
  std::vector<LocalIndex> loop = disk.Rim;
  std::swap(loop[10], loop[11]);
  std::swap(loop[30], loop[31]);
  const LocalIndex left = loop[40];
  loop.erase(loop.begin() + 40);
  double longestBefore = 0.0;
  for (std::size_t a = 0; a < loop.size(); ++a)
  {
    longestBefore = std::max(longestBefore,
      (disk.Hood.Points[static_cast<std::size_t>(loop[a])] -
        disk.Hood.Points[static_cast<std::size_t>(loop[(a + 1) % loop.size()])])
        .norm());
  }

  RepairBoundaryLoop(disk.Hood, disk.Normals, loop, disk.InPatch);
  const std::set<LocalIndex> distinct(loop.begin(), loop.end());
  EXPECT_EQ(distinct.size(), loop.size());
  EXPECT_NE(std::find(loop.begin(), loop.end(), left), loop.end());
  // counter-clockwise around the centre at every step (no zigzag left), steps no longer
  double turned = 0.0;
  for (std::size_t a = 0; a < loop.size(); ++a)
  {
    const Vector3& p = disk.Hood.Points[static_cast<std::size_t>(loop[a])];
    const Vector3& q = disk.Hood.Points[static_cast<std::size_t>(loop[(a + 1) % loop.size()])];
    EXPECT_TRUE(disk.InPatch[static_cast<std::size_t>(loop[a])]);
    EXPECT_GT(p.cross(q).z(), 0.0) << "step " << a;
    EXPECT_LE((p - q).norm(), longestBefore * (1 + 1e-12));
    turned += std::atan2(p.cross(q).z(), p.dot(q));
  }
  EXPECT_NEAR(turned, 2.0 * Pi, 1e-9);
  for (std::size_t i = 0; i < disk.Hood.ActiveCount; ++i)
  {
    if (disk.InPatch[i])
    {
      EXPECT_TRUE(InsideOrOnLoop(disk.Hood, loop, disk.Hood.Points[i])) << "point " << i;
    }
  }
}
