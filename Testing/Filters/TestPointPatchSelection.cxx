// Stage 1 through its VTK interface: vtkPointPatchSelection on synthetic clouds and real scans.
#include "FilterTestUtilities.h"

#include "FoldOverCount.h"
#include "KdTree.h"
#include "vtkMeshlessParameterization.h"
#include "vtkPointDetailData.h"
#include "vtkPointPatchSelection.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

namespace
{

constexpr double Pi = 3.14159265358979323846;

// For every point, the lowest index of a point at the same position: a mesh read from OBJ with
// texture coordinates has a point per triangle corner, and the helpers below work on positions.
std::vector<vtkIdType> FirstAtSamePosition(const Points3& points)
{
  std::map<std::array<double, 3>, vtkIdType> first;
  std::vector<vtkIdType> result(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    result[i] = first
                  .emplace(std::array<double, 3>{ points[i].x(), points[i].y(), points[i].z() },
                    static_cast<vtkIdType>(i))
                  .first->second;
  }
  return result;
}

// Mean distance of a point to its k nearest neighbours (other positions), over the cloud.
double MeanNeighborSpacing(const Points3& points, int k = 10)
{
  const std::vector<vtkIdType> first = FirstAtSamePosition(points);
  Points3 distinct;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (first[i] == static_cast<vtkIdType>(i))
    {
      distinct.push_back(points[i]);
    }
  }
  const KdTree3 tree(distinct);
  std::vector<KdTree3::Neighbor> found;
  double sum = 0.0;
  std::size_t count = 0;
  for (const auto& p : distinct)
  {
    tree.KNearest(p, static_cast<std::size_t>(k) + 1, found);
    for (const auto& nb : found)
    {
      sum += std::sqrt(nb.SquaredDistance);
    }
    count += found.size() - 1; // the point itself adds zero
  }
  return sum / static_cast<double>(count);
}

// Shortest distances from `source` along the edges of the input's polygons (coincident points
// joined): an independent, slightly long estimate of the geodesic distance on a mesh.
std::vector<double> MeshEdgeDistances(vtkPolyData* mesh, vtkIdType source)
{
  const Points3 points = GetPoints(mesh);
  const std::vector<vtkIdType> first = FirstAtSamePosition(points);
  const std::size_t n = points.size();
  std::vector<std::vector<vtkIdType>> adjacent(n);
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    for (vtkIdType j = 0; j < count; ++j)
    {
      const vtkIdType a = first[static_cast<std::size_t>(ids[j])];
      const vtkIdType b = first[static_cast<std::size_t>(ids[(j + 1) % count])];
      adjacent[static_cast<std::size_t>(a)].push_back(b);
      adjacent[static_cast<std::size_t>(b)].push_back(a);
    }
  }
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, vtkIdType>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  const vtkIdType start = first[static_cast<std::size_t>(source)];
  distance[static_cast<std::size_t>(start)] = 0.0;
  queue.push({ 0.0, start });
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[static_cast<std::size_t>(v)])
    {
      continue;
    }
    for (const vtkIdType w : adjacent[static_cast<std::size_t>(v)])
    {
      const double e =
        (points[static_cast<std::size_t>(w)] - points[static_cast<std::size_t>(v)]).norm();
      if (d + e < distance[static_cast<std::size_t>(w)])
      {
        distance[static_cast<std::size_t>(w)] = d + e;
        queue.push({ d + e, w });
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    distance[i] = distance[static_cast<std::size_t>(first[i])];
  }
  return distance;
}

// What a patch output promises whatever the input: the arrays, the map back to the input, a
// closed counter-clockwise boundary loop with short steps. Returns the loop, in order, as
// output point ids.
std::vector<vtkIdType> CheckPatchOutput(vtkPolyData* input, vtkPolyData* output, double spacing)
{
  std::vector<vtkIdType> loop;
  const vtkIdType n = output->GetNumberOfPoints();
  EXPECT_GE(n, 10);
  auto* originalIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("OriginalIds"));
  auto* boundary = vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("BoundaryIndex"));
  vtkDataArray* normals = output->GetPointData()->GetNormals();
  auto* seed = vtkIdTypeArray::SafeDownCast(output->GetFieldData()->GetArray("SeedId"));
  EXPECT_NE(output->GetPointData()->GetArray("GeodesicDistance"), nullptr);
  if (!originalIds || !boundary || !normals || !seed)
  {
    ADD_FAILURE() << "an output array is missing";
    return loop;
  }
  EXPECT_STREQ(normals->GetName(), "Normals");
  EXPECT_EQ(originalIds->GetNumberOfTuples(), n);
  EXPECT_EQ(boundary->GetNumberOfTuples(), n);
  EXPECT_EQ(normals->GetNumberOfTuples(), n);

  // every output point is the input point it names, each input point at most once
  std::set<vtkIdType> seen;
  bool seedInPatch = false;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType id = originalIds->GetValue(i);
    EXPECT_TRUE(seen.insert(id).second);
    EXPECT_GE(id, 0);
    EXPECT_LT(id, input->GetNumberOfPoints());
    double p[3];
    double q[3];
    output->GetPoint(i, p);
    input->GetPoint(id, q);
    EXPECT_EQ(p[0], q[0]);
    EXPECT_EQ(p[1], q[1]);
    EXPECT_EQ(p[2], q[2]);
    double normal[3];
    normals->GetTuple(i, normal);
    EXPECT_NEAR(vtkMath::Norm(normal), 1.0, 1e-5);
    seedInPatch |= id == seed->GetValue(0);
  }
  EXPECT_TRUE(seedInPatch);

  // BoundaryIndex numbers the loop 0 .. L-1, each once
  vtkIdType length = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    length += boundary->GetValue(i) >= 0;
  }
  EXPECT_GE(length, 8);
  loop.assign(static_cast<std::size_t>(length), -1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const int b = boundary->GetValue(i);
    EXPECT_GE(b, -1);
    EXPECT_LT(b, length);
    if (b >= 0 && b < length)
    {
      EXPECT_EQ(loop[static_cast<std::size_t>(b)], -1) << "position " << b << " twice";
      loop[static_cast<std::size_t>(b)] = i;
    }
  }
  if (std::find(loop.begin(), loop.end(), -1) != loop.end())
  {
    ADD_FAILURE() << "the boundary loop has holes";
    return {};
  }

  // closed, with short steps, counter-clockwise around the patch's mean normal
  Vector3 meanNormal = Vector3::Zero();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double normal[3];
    normals->GetTuple(i, normal);
    meanNormal += Vector3(normal[0], normal[1], normal[2]);
  }
  Vector3 area = Vector3::Zero();
  double longest = 0.0;
  Vector3 origin;
  output->GetPoint(loop.front(), origin.data());
  for (std::size_t a = 0; a < loop.size(); ++a)
  {
    Vector3 p;
    Vector3 q;
    output->GetPoint(loop[a], p.data());
    output->GetPoint(loop[(a + 1) % loop.size()], q.data());
    longest = std::max(longest, (q - p).norm());
    area += 0.5 * (p - origin).cross(q - origin);
  }
  EXPECT_LT(longest, 4.0 * spacing);
  EXPECT_GT(area.dot(meanNormal), 0.0);
  return loop;
}

Points3 SpherePoints(std::size_t count)
{
  Points3 points;
  const double golden = Pi * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < count; ++i)
  {
    const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(count);
    const double r = std::sqrt(1.0 - z * z);
    points.emplace_back(r * std::cos(golden * static_cast<double>(i)),
      r * std::sin(golden * static_cast<double>(i)), z);
  }
  return points;
}

} // namespace

TEST(PointPatchSelection, SyntheticCloud)
{
  const auto grid = synthetic::MakeBumpyGrid(60, { { 0.5, 0.5, 0.2, 0.03 } });
  auto input = MakePolyData(grid.Points);
  vtkNew<vtkDoubleArray> weight;
  weight->SetName("Weight");
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    weight->InsertNextValue(0.5 * static_cast<double>(i));
  }
  input->GetPointData()->AddArray(weight);

  vtkNew<vtkPointPatchSelection> select;
  select->SetInputData(input);
  select->SetSeedPoint(0.5, 0.5, 0.1);
  select->SetRadius(0.3);
  auto [ok, message] = UpdateCapturingErrors(select);
  ASSERT_TRUE(ok) << message;
  vtkPolyData* output = select->GetOutput();
  CheckPatchOutput(input, output, MeanNeighborSpacing(grid.Points));

  // input arrays travel with their points; the cloud's vertex cells are renumbered
  vtkDataArray* copied = output->GetPointData()->GetArray("Weight");
  ASSERT_NE(copied, nullptr);
  auto* originalIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("OriginalIds"));
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    EXPECT_EQ(copied->GetComponent(i, 0), 0.5 * static_cast<double>(originalIds->GetValue(i)));
  }
  // the patch follows the surface reconstructed through the cloud: its faces are the output's
  // polygons (a disk of n points has about 2n), over every patch point
  ASSERT_TRUE(output->GetFieldData()->GetArray("SurfaceReconstructed"));
  EXPECT_EQ(output->GetFieldData()->GetArray("SurfaceReconstructed")->GetTuple1(0), 1.0);
  EXPECT_EQ(output->GetNumberOfVerts(), 0);
  EXPECT_GT(output->GetNumberOfPolys(), 3 * output->GetNumberOfPoints() / 2);
  std::vector<char> inFace(static_cast<std::size_t>(output->GetNumberOfPoints()), 0);
  for (const auto& f : vtkPointDetailData::FaceTriangles(output))
  {
    for (const Index v : f)
    {
      inFace[static_cast<std::size_t>(v)] = 1;
    }
  }
  EXPECT_EQ(std::count(inFace.begin(), inFace.end(), 0), 0) << "patch points in no face";

  // the patch is the disk: the bump lengthens geodesics a little over the flat distance
  const double h = 1.0 / 59;
  const Vector3 center(0.5, 0.5, 0.0);
  std::size_t inside = 0;
  std::size_t expected = 0;
  std::set<vtkIdType> ids;
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    ids.insert(originalIds->GetValue(i));
  }
  for (std::size_t i = 0; i < grid.Points.size(); ++i)
  {
    const Vector3 flat(grid.Points[i].x(), grid.Points[i].y(), 0.0);
    const double d = (flat - center).norm();
    if (d < 0.9 * 0.3 - h)
    {
      ++expected;
      inside += ids.count(static_cast<vtkIdType>(i));
    }
    if (d > 0.3 + h)
    {
      EXPECT_EQ(ids.count(static_cast<vtkIdType>(i)), 0u);
    }
  }
  EXPECT_EQ(inside, expected);

  // selected by its rim alone, the cloud's vertex cells are renumbered, and a cloud without
  // cells gets one vertex per patch point
  select->ReconstructSurfaceOff();
  std::tie(ok, message) = UpdateCapturingErrors(select);
  ASSERT_TRUE(ok) << message;
  EXPECT_EQ(select->GetOutput()->GetNumberOfVerts(), select->GetOutput()->GetNumberOfPoints());
  EXPECT_EQ(select->GetOutput()->GetNumberOfPolys(), 0);
  EXPECT_EQ(
    select->GetOutput()->GetFieldData()->GetArray("SurfaceReconstructed")->GetTuple1(0), 0.0);
  auto bare = vtkSmartPointer<vtkPolyData>::New();
  bare->SetPoints(input->GetPoints());
  select->SetInputData(bare);
  std::tie(ok, message) = UpdateCapturingErrors(select);
  ASSERT_TRUE(ok) << message;
  EXPECT_EQ(select->GetOutput()->GetNumberOfVerts(), select->GetOutput()->GetNumberOfPoints());
  // estimated normals of a sheet point up
  vtkDataArray* normals = select->GetOutput()->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
  {
    EXPECT_GT(normals->GetComponent(i, 2), 0.5);
  }
}

TEST(PointPatchSelection, GivenNormalsAreKeptAndOriented)
{
  const Points3 points = SpherePoints(6000);
  Points3 inward;
  for (const auto& p : points)
  {
    inward.push_back(-p);
  }
  // flip a third of them: the output must agree with the seed's again
  Points3 mixed = inward;
  for (std::size_t i = 0; i < mixed.size(); i += 3)
  {
    mixed[i] = -mixed[i];
  }
  vtkNew<vtkPointPatchSelection> select;
  select->SetSeedPoint(0.0, 0.0, 1.0);
  select->SetRadius(0.9);
  auto input = MakePolyData(points, nullptr, &mixed);
  select->SetInputData(input);
  auto [ok, message] = UpdateCapturingErrors(select);
  ASSERT_TRUE(ok) << message;
  vtkPolyData* output = select->GetOutput();
  CheckPatchOutput(input, output, MeanNeighborSpacing(points));
  const vtkIdType seed =
    vtkIdTypeArray::SafeDownCast(output->GetFieldData()->GetArray("SeedId"))->GetValue(0);
  const double seedSign =
    mixed[static_cast<std::size_t>(seed)].dot(points[static_cast<std::size_t>(seed)]) < 0 ? -1.0
                                                                                          : 1.0;
  vtkDataArray* normals = output->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    double p[3];
    double n[3];
    output->GetPoint(i, p);
    normals->GetTuple(i, n);
    EXPECT_GT(seedSign * vtkMath::Dot(p, n), 0.99);
  }
}

TEST(PointPatchSelection, MarkedPoints)
{
  const auto grid = synthetic::MakeBumpyGrid(50, {});
  auto input = MakePolyData(grid.Points);
  vtkNew<vtkIntArray> brush;
  brush->SetName("Brush");
  std::size_t marked = 0;
  for (const auto& p : grid.Points)
  {
    const bool in = (p - Vector3(0.4, 0.6, 0.0)).norm() < 0.25;
    brush->InsertNextValue(in ? 3 : 0);
    marked += in;
  }
  input->GetPointData()->AddArray(brush);
  vtkNew<vtkPointPatchSelection> select;
  select->SetInputData(input);
  select->SetSelectionArrayName("Brush");
  select->SetRadius(-1.0); // unused when marking
  auto [ok, message] = UpdateCapturingErrors(select);
  ASSERT_TRUE(ok) << message;
  vtkPolyData* output = select->GetOutput();
  CheckPatchOutput(input, output, MeanNeighborSpacing(grid.Points));
  EXPECT_GT(
    output->GetNumberOfPoints(), static_cast<vtkIdType>(0.95 * static_cast<double>(marked)));
  vtkDataArray* copied = output->GetPointData()->GetArray("Brush");
  ASSERT_NE(copied, nullptr);
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    EXPECT_EQ(copied->GetComponent(i, 0), 3);
  }
  const vtkIdType seed =
    vtkIdTypeArray::SafeDownCast(output->GetFieldData()->GetArray("SeedId"))->GetValue(0);
  EXPECT_LT((grid.Points[static_cast<std::size_t>(seed)] - Vector3(0.4, 0.6, 0.0)).norm(), 0.05);

  // an empty name selects the geodesic disk again
  select->SetSelectionArrayName("");
  select->SetSeedPoint(0.5, 0.5, 0.0);
  select->SetRadius(0.2);
  std::tie(ok, message) = UpdateCapturingErrors(select);
  EXPECT_TRUE(ok) << message;
}

TEST(PointPatchSelection, RealScans)
{
  struct Case
  {
    const char* File;
    double Fraction; // radius as a fraction of the bounding box diagonal
    double Seed[3];  // seed position, as fractions of the bounding box
  };
  const Case cases[] = {
    { "stanford-bunny.obj", 0.1, { 0.4, 1.0, 0.5 } }, // the back
    { "stanford-bunny.obj", 0.1, { 1.0, 0.4, 0.5 } }, // the chest
    { "nefertiti.obj", 0.1, { 0.5, 0.5, 1.0 } },      // the face
    { "homer.obj", 0.1, { 0.5, 0.55, 1.0 } },         // the belly
    { "spot.obj", 0.15, { 0.5, 1.0, 0.5 } },          // the back; a point per triangle corner
  };
  int tested = 0;
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.File);
    vtkSmartPointer<vtkPolyData> input = ReadSharedModel(c.File);
    if (!input)
    {
      continue;
    }
    ++tested;
    const Points3 points = GetPoints(input);
    const double diagonal = std::sqrt(input->GetLength2());
    const double radius = c.Fraction * diagonal;
    double bounds[6];
    input->GetBounds(bounds);
    vtkNew<vtkPointPatchSelection> select;
    select->SetInputData(input);
    select->SetSeedPoint(bounds[0] + c.Seed[0] * (bounds[1] - bounds[0]),
      bounds[2] + c.Seed[1] * (bounds[3] - bounds[2]),
      bounds[4] + c.Seed[2] * (bounds[5] - bounds[4]));
    select->SetRadius(radius);
    auto [ok, message] = UpdateCapturingErrors(select);
    ASSERT_TRUE(ok) << message;
    vtkPolyData* output = select->GetOutput();
    CheckPatchOutput(input, output, MeanNeighborSpacing(points));

    // roughly the geodesic disk: inside the Euclidean ball, and holding (nearly) all points
    // that are well inside along the mesh's edges (which overestimate geodesics a little)
    const vtkIdType seed =
      vtkIdTypeArray::SafeDownCast(output->GetFieldData()->GetArray("SeedId"))->GetValue(0);
    const std::vector<double> meshDistance = MeshEdgeDistances(input, seed);
    auto* originalIds =
      vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("OriginalIds"));
    std::vector<char> inPatch(points.size(), 0);
    for (vtkIdType i = 0; i < originalIds->GetNumberOfTuples(); ++i)
    {
      inPatch[static_cast<std::size_t>(originalIds->GetValue(i))] = 1;
      EXPECT_LE((points[static_cast<std::size_t>(originalIds->GetValue(i))] -
                  points[static_cast<std::size_t>(seed)])
                  .norm(),
        radius * (1 + 1e-12));
    }
    std::size_t wellInside = 0;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      if (meshDistance[i] < 0.8 * radius)
      {
        ++wellInside;
        kept += inPatch[i];
      }
    }
    EXPECT_GT(wellInside, 50u);
    EXPECT_GE(kept, static_cast<std::size_t>(0.97 * static_cast<double>(wellInside)));

    // exactly the mesh's triangles inside the patch come along, renumbered
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    vtkIdType inside = 0;
    vtkCellArray* inputPolys = input->GetPolys();
    for (inputPolys->InitTraversal(); inputPolys->GetNextCell(count, ids);)
    {
      bool all = true;
      for (vtkIdType j = 0; j < count; ++j)
      {
        all = all && inPatch[static_cast<std::size_t>(ids[j])];
      }
      inside += all;
    }
    EXPECT_GT(inside, 0);
    EXPECT_EQ(output->GetNumberOfPolys(), inside);
    vtkCellArray* polys = output->GetPolys();
    std::size_t agreeing = 0;
    std::size_t edges = 0;
    vtkDataArray* normals = output->GetPointData()->GetNormals();
    for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
    {
      for (vtkIdType j = 0; j < count; ++j)
      {
        ASSERT_GE(ids[j], 0);
        ASSERT_LT(ids[j], output->GetNumberOfPoints());
        double a[3];
        double b[3];
        normals->GetTuple(ids[j], a);
        normals->GetTuple(ids[(j + 1) % count], b);
        agreeing += vtkMath::Dot(a, b) > 0;
        ++edges;
      }
    }
    // consistently oriented normals agree across (nearly) every edge of the mesh
    EXPECT_GT(agreeing, 0.995 * static_cast<double>(edges));
  }
  if (tested == 0)
  {
    GTEST_SKIP() << "no real scans in " << SharedDataPath("");
  }
}

TEST(PointPatchSelection, BadInputFailsWithAClearError)
{
  vtkNew<vtkPointPatchSelection> select;
  select->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  auto [ok, message] = UpdateCapturingErrors(select);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("no points"), std::string::npos) << message;

  const auto grid = synthetic::MakeBumpyGrid(20, {});
  Points3 bad = grid.Points;
  bad[3].x() = std::numeric_limits<double>::quiet_NaN();
  select->SetInputData(MakePolyData(bad));
  select->SetSeedPoint(0.5, 0.5, 0.0);
  select->SetRadius(0.3);
  std::tie(ok, message) = UpdateCapturingErrors(select);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("NaN"), std::string::npos) << message;

  select->SetInputData(MakePolyData(grid.Points));
  select->SetRadius(0.0);
  std::tie(ok, message) = UpdateCapturingErrors(select);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("radius must be positive"), std::string::npos) << message;

  select->SetRadius(0.3);
  select->SetSelectionArrayName("Painted");
  std::tie(ok, message) = UpdateCapturingErrors(select);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("\"Painted\""), std::string::npos) << message;

  auto unpainted = MakePolyData(grid.Points);
  vtkNew<vtkIntArray> painted;
  painted->SetName("Painted");
  painted->SetNumberOfTuples(unpainted->GetNumberOfPoints());
  painted->FillValue(0);
  unpainted->GetPointData()->AddArray(painted);
  select->SetInputData(unpainted);
  std::tie(ok, message) = UpdateCapturingErrors(select);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("no point is marked"), std::string::npos) << message;
  select->SetSelectionArrayName(nullptr);

  // a closed surface swallowed whole
  select->SetInputData(MakePolyData(SpherePoints(3000)));
  select->SetSeedPoint(0, 0, 1);
  select->SetRadius(5.0);
  std::tie(ok, message) = UpdateCapturingErrors(select);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("not disk-like"), std::string::npos) << message;

  Points3 line;
  for (int i = 0; i < 60; ++i)
  {
    line.emplace_back(0.01 * i, 0.0, 0.0);
  }
  select->SetInputData(MakePolyData(line));
  select->SetSeedPoint(0.3, 0, 0);
  select->SetRadius(0.2);
  std::tie(ok, message) = UpdateCapturingErrors(select);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("collinear"), std::string::npos) << message;

  // and it recovers on good input
  select->SetInputData(MakePolyData(grid.Points));
  select->SetSeedPoint(0.5, 0.5, 0.0);
  select->SetRadius(0.3);
  std::tie(ok, message) = UpdateCapturingErrors(select);
  EXPECT_TRUE(ok) << message;
  EXPECT_GT(select->GetOutput()->GetNumberOfPoints(), 10);
}

TEST(PointPatchSelection, AWiderNeighborhoodClosesTheRimOfAStretchedSampling)
{
  // ogre.obj is meshed adaptively: around this seed its 10 nearest neighbours do not see the rim
  // of its bare points close; 16 do (as a mesh, its faces give the rim)
  auto ogre = ReadSharedModel("ogre.obj");
  ASSERT_TRUE(ogre) << "missing " << SharedDataPath("ogre.obj");
  const double diagonal = std::sqrt(ogre->GetLength2());
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(ogre->GetPoints());
  vtkNew<vtkPointPatchSelection> selection;
  selection->SetInputData(cloud);
  selection->SetSeedPoint(
    ogre->GetPoint(static_cast<vtkIdType>(0.2 * (ogre->GetNumberOfPoints() - 1))));
  selection->SetRadius(0.12 * diagonal);
  selection->WidenNeighborhoodOff();
  selection->ReconstructSurfaceOff(); // (the rim decides)
  auto [ok, message] = UpdateCapturingErrors(selection);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("not disk-like"), std::string::npos) << message;
  selection->WidenNeighborhoodOn();
  std::tie(ok, message) = UpdateCapturingErrors(selection);
  ASSERT_TRUE(ok) << message;
  EXPECT_GT(selection->GetOutput()->GetNumberOfPoints(), 100);
  EXPECT_GT(
    selection->GetOutput()->GetFieldData()->GetArray("NumberOfNeighborsUsed")->GetTuple1(0), 10);
  // the surface reconstructed through the stretched sampling has wide gaps (where the front
  // finds no Delaunay facet to close them with), which the wider neighbourhood sees round: the
  // patch follows the surface
  selection->ReconstructSurfaceOn();
  std::tie(ok, message) = UpdateCapturingErrors(selection);
  ASSERT_TRUE(ok) << message;
  EXPECT_EQ(
    selection->GetOutput()->GetFieldData()->GetArray("SurfaceReconstructed")->GetTuple1(0), 1.0);
  EXPECT_GT(selection->GetOutput()->GetNumberOfPoints(), 100);
}

TEST(PointPatchSelection, ASeedOnAClosedPartOfAMeshIsRefused)
{
  // ogre.obj's teeth are closed parts of the mesh a spacing from its lips: the nearest
  // neighbours join them, but a patch on a tooth is the tooth, which has no rim
  auto ogre = ReadSharedModel("ogre.obj");
  ASSERT_TRUE(ogre) << "missing " << SharedDataPath("ogre.obj");
  vtkNew<vtkPointPatchSelection> selection;
  selection->SetInputData(ogre);
  selection->SetSeedPoint(
    ogre->GetPoint(static_cast<vtkIdType>(0.15 * (ogre->GetNumberOfPoints() - 1))));
  selection->SetRadius(0.12 * std::sqrt(ogre->GetLength2()));
  const auto [ok, message] = UpdateCapturingErrors(selection);
  EXPECT_FALSE(ok);
  EXPECT_NE(message.find("closed part of the mesh"), std::string::npos) << message;
  EXPECT_EQ(selection->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(PointPatchSelection, OnAMeshTheLoopIsTheBoundaryOfThePatchFaces)
{
  // Around these seeds of nefertiti.obj the loop ordered from the rim points skipped 65 of the
  // 146 vertices on the boundary of the patch's faces (and passed through 10 inside), and the
  // faces there folded over in UV. The loop is now that boundary, and nothing folds.
  auto nefertiti = ReadSharedModel("nefertiti.obj");
  ASSERT_TRUE(nefertiti) << "missing " << SharedDataPath("nefertiti.obj");
  for (vtkIdType seed : { 6168, 5944, 14070 })
  {
    vtkNew<vtkPointPatchSelection> selection;
    selection->SetInputData(nefertiti);
    selection->SetSeedPoint(nefertiti->GetPoint(seed));
    selection->SetRadius(0.12 * std::sqrt(nefertiti->GetLength2()));
    vtkNew<vtkMeshlessParameterization> parameterization;
    parameterization->SetInputConnection(selection->GetOutputPort());
    parameterization->SetSimplifiedPointCount(2000);
    const auto [ok, message] = UpdateCapturingErrors(parameterization);
    ASSERT_TRUE(ok) << message;
    vtkPolyData* patch = parameterization->GetOutput();
    // the edges one face uses, and the steps of the loop
    std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
    for (const auto& t : vtkPointDetailData::FaceTriangles(patch))
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = t[static_cast<std::size_t>(k)],
                        b = t[static_cast<std::size_t>((k + 1) % 3)];
        ++uses[{ std::min(a, b), std::max(a, b) }];
      }
    }
    vtkDataArray* boundaryIndex = patch->GetPointData()->GetArray("BoundaryIndex");
    std::vector<std::pair<double, vtkIdType>> loop;
    for (vtkIdType i = 0; i < patch->GetNumberOfPoints(); ++i)
    {
      if (boundaryIndex->GetTuple1(i) >= 0)
      {
        loop.emplace_back(boundaryIndex->GetTuple1(i), i);
      }
    }
    std::sort(loop.begin(), loop.end());
    std::size_t steps = 0;
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      const vtkIdType a = loop[k].second, b = loop[(k + 1) % loop.size()].second;
      const auto at = uses.find({ std::min(a, b), std::max(a, b) });
      steps += at != uses.end() && at->second == 1;
    }
    const std::size_t boundaryEdges = static_cast<std::size_t>(
      std::count_if(uses.begin(), uses.end(), [](const auto& e) { return e.second == 1; }));
    EXPECT_EQ(steps, loop.size()) << "seed " << seed
                                  << ": a step of the loop is no boundary edge of the faces";
    // (inside the loop, a hole of the scan may have its own boundary)
    EXPECT_LE(loop.size(), boundaryEdges) << "seed " << seed;
    EXPECT_GT(loop.size(), boundaryEdges * 8 / 10) << "seed " << seed;
    const auto turns = pointdetail::CountUVOrientationFlips(
      GetVectors2(patch, "UV"), vtkPointDetailData::FaceTriangles(patch));
    EXPECT_EQ(turns.Flipped, 0) << "seed " << seed << ": faces folded over in UV";
  }
}
