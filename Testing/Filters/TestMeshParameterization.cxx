// vtkMeshlessParameterization on a mesh patch, solved over its faces (SolveOverMeshFaces): faces
// wound either way are wound alike before folds are counted, and a mesh whose points the
// meshless solve cannot join to the loop is still parameterized, by its faces.
#include "FilterTestUtilities.h"

#include "DelaunayTriangulation2.h"
#include "FoldOverCount.h"
#include "vtkMeshlessParameterization.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <map>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

namespace
{

struct PlanarMesh
{
  Points3 Points;
  std::vector<std::array<Index, 3>> Faces; // counter-clockwise seen from +z
};

// the Delaunay triangulation of the points on z = 0, as the selection would deliver it: normals
// +z, BoundaryIndex along its outer boundary (counter-clockwise), faces wound as `winding` says
// (false: reversed)
vtkSmartPointer<vtkPolyData> MeshPatch(const PlanarMesh& mesh, const std::vector<char>& winding)
{
  const Points3 normals(mesh.Points.size(), Vector3::UnitZ());
  auto data = MakePolyData(mesh.Points, nullptr, &normals);
  vtkNew<vtkCellArray> polys;
  std::map<Index, Index> next; // the boundary: edges of one face, as the faces run them
  std::map<std::pair<Index, Index>, int> uses;
  for (std::size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    const auto& t = mesh.Faces[f];
    const vtkIdType ids[3] = { t[0], winding[f] ? t[1] : t[2], winding[f] ? t[2] : t[1] };
    polys->InsertNextCell(3, ids);
    for (int k = 0; k < 3; ++k)
    {
      uses[{ t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)] }]++;
    }
  }
  for (const auto& [edge, count] : uses)
  {
    if (!uses.count({ edge.second, edge.first }))
    {
      next[edge.first] = edge.second;
    }
  }
  data->SetVerts(nullptr);
  data->SetPolys(polys);
  vtkNew<vtkIntArray> boundary;
  boundary->SetName("BoundaryIndex");
  boundary->SetNumberOfValues(static_cast<vtkIdType>(mesh.Points.size()));
  boundary->FillValue(-1);
  const Index start = next.begin()->first;
  int position = 0;
  for (Index v = start;; v = next.at(v))
  {
    boundary->SetValue(v, position++);
    if (next.at(v) == start)
    {
      break;
    }
  }
  data->GetPointData()->AddArray(boundary);
  return data;
}

PlanarMesh Triangulate(const Points3& points)
{
  Points2 flat;
  for (const Vector3& p : points)
  {
    flat.emplace_back(p.x(), p.y());
  }
  return { points, TriangulatedParameters(flat) };
}

// a jittered 12 x 12 grid on the unit square
Points3 Grid()
{
  Points3 points;
  for (int j = 0; j < 12; ++j)
  {
    for (int i = 0; i < 12; ++i)
    {
      const bool inside = i > 0 && i < 11 && j > 0 && j < 11;
      points.emplace_back((i + (inside ? 0.3 * std::sin(7.1 * (i + 12 * j)) : 0.0)) / 11.0,
        (j + (inside ? 0.3 * std::cos(3.7 * (i + 12 * j)) : 0.0)) / 11.0, 0.0);
    }
  }
  return points;
}

// every face (wound alike) turns the same way in UV
Index FoldedFaces(const PlanarMesh& mesh, vtkPolyData* output)
{
  return CountUVOrientationFlips(GetVectors2(output, "UV"), mesh.Faces).Flipped;
}

} // namespace

TEST(MeshParameterizationFilter, FacesWoundEitherWayAreWoundAlikeFirst)
{
  const PlanarMesh mesh = Triangulate(Grid());
  std::vector<char> winding(mesh.Faces.size());
  for (std::size_t f = 0; f < winding.size(); ++f)
  {
    winding[f] = f % 2 == 0; // every other face the other way round
  }
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputData(MeshPatch(mesh, winding));
  const auto [ok, message] = UpdateCapturingErrors(parameterization);
  ASSERT_TRUE(ok) << message;
  vtkFieldData* fd = parameterization->GetOutput()->GetFieldData();
  ASSERT_TRUE(fd->GetArray("SolvedOverFaces") && fd->GetArray("FoldedFacesAfter"));
  EXPECT_EQ(fd->GetArray("SolvedOverFaces")->GetTuple1(0), 1.0);
  // counted on the faces as given, half of them would turn against the others
  EXPECT_EQ(fd->GetArray("FoldedFacesBefore")->GetTuple1(0), 0.0);
  EXPECT_EQ(fd->GetArray("FoldedFacesAfter")->GetTuple1(0), 0.0);
  EXPECT_EQ(FoldedFaces(mesh, parameterization->GetOutput()), 0);
}

TEST(MeshParameterizationFilter, FacesStandInWhereTheMeshlessSolveCannotJoinThePoints)
{
  // each grid point a tight group of four: three nearest neighbours stay in the group, so the
  // meshless rings of the inner groups never reach the loop; the faces join them all
  Points3 points;
  for (const Vector3& p : Grid())
  {
    const bool inside = p.x() > 0 && p.x() < 1 && p.y() > 0 && p.y() < 1;
    points.push_back(p);
    if (inside)
    {
      for (const Vector3& d :
        { Vector3(0.004, 0.001, 0), Vector3(-0.001, 0.004, 0), Vector3(-0.003, -0.003, 0) })
      {
        points.push_back(p + d);
      }
    }
  }
  const PlanarMesh mesh = Triangulate(points);
  const std::vector<char> winding(mesh.Faces.size(), 1);
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputData(MeshPatch(mesh, winding));
  parameterization->SetNumberOfNeighbors(3);
  parameterization->SolveOverMeshFacesOff();
  const auto [meshless, why] = UpdateCapturingErrors(parameterization);
  EXPECT_FALSE(meshless);
  EXPECT_NE(why.find("not connected to the boundary"), std::string::npos) << why;

  parameterization->SolveOverMeshFacesOn();
  const auto [ok, message] = UpdateCapturingErrors(parameterization);
  ASSERT_TRUE(ok) << message;
  vtkFieldData* fd = parameterization->GetOutput()->GetFieldData();
  ASSERT_TRUE(fd->GetArray("SolvedOverFaces"));
  EXPECT_EQ(fd->GetArray("SolvedOverFaces")->GetTuple1(0), 1.0);
  EXPECT_EQ(FoldedFaces(mesh, parameterization->GetOutput()), 0);
}
