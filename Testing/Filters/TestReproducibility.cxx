// Results follow the geometry, not the numbering: the same scan with its points stored in
// another order (and its faces renumbered and reordered) gives the same patch, boundary loop,
// parameters and detail, point for point.
#include "FilterTestUtilities.h"

#include "vtkGeometricDetailExtraction.h"
#include "vtkMeshlessParameterization.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPointPatchSelection.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

using namespace pointdetail;
using namespace pointdetail::testing_vtk;

namespace
{

// `model`'s points in the order `order` (new point i is old point order[i]), its faces
// renumbered and in reverse order, each starting at another corner
vtkSmartPointer<vtkPolyData> Reordered(
  vtkPolyData* model, const std::vector<vtkIdType>& order, bool faces)
{
  std::vector<vtkIdType> renumbered(order.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(order.size()));
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    renumbered[static_cast<std::size_t>(order[i])] = static_cast<vtkIdType>(i);
    points->SetPoint(static_cast<vtkIdType>(i), model->GetPoint(order[i]));
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(points);
  if (faces)
  {
    std::vector<std::vector<vtkIdType>> cells;
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    for (model->GetPolys()->InitTraversal(); model->GetPolys()->GetNextCell(n, ids);)
    {
      std::vector<vtkIdType> cell(ids, ids + n);
      std::rotate(cell.begin(),
        cell.begin() + static_cast<std::ptrdiff_t>(cells.size() % cell.size()), cell.end());
      for (auto& v : cell)
      {
        v = renumbered[static_cast<std::size_t>(v)];
      }
      cells.push_back(cell);
    }
    vtkNew<vtkCellArray> polys;
    for (auto c = cells.rbegin(); c != cells.rend(); ++c)
    {
      polys->InsertNextCell(static_cast<vtkIdType>(c->size()), c->data());
    }
    result->SetPolys(polys);
  }
  return result;
}

struct PatchResult
{
  std::map<vtkIdType, std::vector<double>> ByPoint; // model index -> boundary index, UV, detail
  bool Ok = false;
  bool SurfaceReconstructed = false;
};

// the pipeline on `input`, whose point i is model point order[i]
PatchResult Run(vtkPolyData* input, const std::vector<vtkIdType>& order, const double seed[3],
  double radius, bool reconstruct)
{
  vtkNew<vtkPointPatchSelection> selection;
  selection->SetInputData(input);
  selection->SetSeedPoint(seed[0], seed[1], seed[2]);
  selection->SetRadius(radius);
  selection->SetReconstructBoundary(reconstruct);
  selection->SetReconstructSurface(reconstruct);
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputConnection(selection->GetOutputPort());
  parameterization->SetSimplifiedPointCount(1000);
  FittedDetail detail(nullptr, 4);
  detail.Fit->SetInputConnection(parameterization->GetOutputPort());
  detail.Extraction->SetInputConnection(parameterization->GetOutputPort());
  PatchResult result;
  if (!UpdateCapturingErrors(detail.Extraction).first)
  {
    return result;
  }
  vtkPolyData* out = detail.Extraction->GetOutput();
  auto* ids = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("OriginalIds"));
  vtkDataArray* loop = out->GetPointData()->GetArray("BoundaryIndex");
  vtkDataArray* uv = out->GetPointData()->GetArray("ParameterUV");
  vtkDataArray* height = out->GetPointData()->GetArray("Detail");
  if (!ids || !loop || !uv || !height)
  {
    return result;
  }
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    std::vector<double> values{ loop->GetTuple1(i), uv->GetComponent(i, 0),
      uv->GetComponent(i, 1) };
    for (int c = 0; c < height->GetNumberOfComponents(); ++c)
    {
      values.push_back(height->GetComponent(i, c));
    }
    result.ByPoint[order[static_cast<std::size_t>(ids->GetValue(i))]] = values;
  }
  vtkDataArray* surface =
    detail.Extraction->GetOutput()->GetFieldData()->GetArray("SurfaceReconstructed");
  result.SurfaceReconstructed = surface && surface->GetTuple1(0) > 0;
  result.Ok = true;
  return result;
}

void ExpectSameUnderShuffles(
  const char* file, const double seed[3], double radiusFraction, bool faces, bool reconstruct)
{
  auto model = ReadSharedModel(file);
  ASSERT_TRUE(model) << "missing " << SharedDataPath(file);
  const double diagonal = std::sqrt(model->GetLength2());
  std::vector<vtkIdType> identity(static_cast<std::size_t>(model->GetNumberOfPoints()));
  std::iota(identity.begin(), identity.end(), vtkIdType(0));
  const PatchResult reference =
    Run(Reordered(model, identity, faces), identity, seed, radiusFraction * diagonal, reconstruct);
  ASSERT_TRUE(reference.Ok) << file;
  ASSERT_GT(reference.ByPoint.size(), 1000u) << file;
  EXPECT_EQ(reference.SurfaceReconstructed, reconstruct && !faces) << file;
  std::mt19937_64 random(11);
  for (int shuffle = 0; shuffle < 2; ++shuffle)
  {
    std::vector<vtkIdType> order = identity;
    std::shuffle(order.begin(), order.end(), random);
    const PatchResult other =
      Run(Reordered(model, order, faces), order, seed, radiusFraction * diagonal, reconstruct);
    ASSERT_TRUE(other.Ok) << file << " shuffle " << shuffle;
    ASSERT_EQ(other.ByPoint.size(), reference.ByPoint.size())
      << file << " shuffle " << shuffle << ": another patch";
    double worstUV = 0.0, worstDetail = 0.0;
    int loopMoved = 0;
    for (const auto& [point, values] : reference.ByPoint)
    {
      const auto at = other.ByPoint.find(point);
      ASSERT_NE(at, other.ByPoint.end()) << file << ": point " << point << " left the patch";
      loopMoved += at->second[0] != values[0] ? 1 : 0;
      for (std::size_t k = 1; k < values.size(); ++k)
      {
        double& worst = k < 3 ? worstUV : worstDetail;
        worst = std::max(worst, std::abs(at->second[k] - values[k]));
      }
    }
    EXPECT_EQ(loopMoved, 0) << file << " shuffle " << shuffle
                            << ": the boundary loop starts elsewhere";
    EXPECT_LT(worstUV, 1e-9) << file << " shuffle " << shuffle; // (on the unit square)
    EXPECT_LT(worstDetail, 1e-9 * diagonal) << file << " shuffle " << shuffle;
  }
}

} // namespace

TEST(Reproducibility, ACloudsPatchFollowsItsGeometryNotItsNumbering)
{
  const double haunch[3] = { 0.027682, 0.086241, 0.045397 };
  ExpectSameUnderShuffles("stanford-bunny.obj", haunch, 0.16, false, false);
}

// the surface reconstructed through the cloud (and the rim's, where it gives no disk) follows
// the positions too: the same triangles, wound the same way, whatever the numbering
TEST(Reproducibility, ACloudsReconstructedPatchFollowsItsGeometryNotItsNumbering)
{
  const double haunch[3] = { 0.027682, 0.086241, 0.045397 };
  ExpectSameUnderShuffles("stanford-bunny.obj", haunch, 0.16, false, true);
  const double face[3] = { 4.95434, -178.217, 1.38828 };
  ExpectSameUnderShuffles("nefertiti.obj", face, 0.12, false, true);
}

TEST(Reproducibility, AMeshsPatchFollowsItsGeometryNotItsNumbering)
{
  const double face[3] = { 4.95434, -178.217, 1.38828 };
  ExpectSameUnderShuffles("nefertiti.obj", face, 0.12, true, false);
}
