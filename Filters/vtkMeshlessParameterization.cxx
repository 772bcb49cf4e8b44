#include "vtkMeshlessParameterization.h"

#include "Error.h"
#include "FoldOverCount.h"
#include "MeshUntangling.h"
#include "MeshlessParameterization.h"
#include "NeighborGraph.h"
#include "NormalEstimation.h"
#include "vtkPointDetailData.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMeshlessParameterization);

vtkMeshlessParameterization::vtkMeshlessParameterization() = default;

int vtkMeshlessParameterization::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMeshlessParameterization::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::Points3 points, normals;
  if (!ReadPoints(input, points, error) || !ReadNormals(input, normals, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkDataArray* boundaryIndex = input->GetPointData()->GetArray(BoundaryIndexName);
  if (!boundaryIndex || boundaryIndex->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro(<< "the input has no point array \"" << BoundaryIndexName
                  << "\" (the ordered boundary loop); select the patch with vtkPointPatchSelection");
    return 0;
  }
  // the loop: points with a boundary index, in the order of that index
  std::vector<std::pair<double, pointdetail::Index>> loop;
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    const double position = boundaryIndex->GetComponent(i, 0);
    if (position >= 0)
    {
      loop.emplace_back(position, i);
    }
  }
  std::sort(loop.begin(), loop.end());
  for (std::size_t k = 1; k < loop.size(); ++k)
  {
    if (loop[k].first == loop[k - 1].first)
    {
      vtkErrorMacro(<< "two points have the same " << BoundaryIndexName << " " << loop[k].first
                    << ": the boundary loop is not a simple ordered loop");
      return 0;
    }
  }
  pointdetail::IndexList boundary;
  for (const auto& entry : loop)
  {
    boundary.push_back(entry.second);
  }

  pointdetail::MeshlessParameterizationOptions options;
  options.NumberOfNeighbors = this->NumberOfNeighbors;
  options.SimplifiedPointCount = this->SimplifiedPointCount;
  std::copy(this->ParameterBounds, this->ParameterBounds + 4, options.Bounds.begin());
  if (std::any_of(this->Corners, this->Corners + 4, [](int c) { return c >= 0; }))
  {
    for (int k = 0; k < 4; ++k)
    {
      // BoundaryIndex value -> position in the loop
      const auto it = std::find_if(loop.begin(), loop.end(),
        [&](const std::pair<double, pointdetail::Index>& e) { return e.first == this->Corners[k]; });
      if (it == loop.end())
      {
        vtkErrorMacro(<< "corner " << k << " (BoundaryIndex " << this->Corners[k]
                      << ") is not a point of the boundary loop");
        return 0;
      }
      options.Corners[k] = it - loop.begin();
    }
  }

  pointdetail::MeshlessParameterizationResult result;
  pointdetail::FoldOverReport folds;
  pointdetail::UntanglingReport untangled;
  try
  {
    if (normals.empty())
    {
      // the loop's orientation needs normals; estimate them as the selection would
      const pointdetail::NeighborGraph graph =
        pointdetail::NeighborGraph::KNearest(points, this->NumberOfNeighbors);
      normals = pointdetail::EstimateNormals(points, this->NumberOfNeighbors, graph);
    }
    result = pointdetail::ParameterizeMeshless(
      points, normals, boundary, options, MakeProgress(this, 0.0, this->ComputeFoldOvers ? 0.6 : 1.0));
    if (this->UntangleMeshFaces && input->GetNumberOfPolys() > 0)
    {
      std::vector<char> fixed(points.size(), 0);
      for (pointdetail::Index b : boundary)
      {
        fixed[static_cast<std::size_t>(b)] = 1;
      }
      untangled = pointdetail::UntangleOverMesh(result.UV, points, FaceTriangles(input), fixed);
      if (untangled.After > 0)
      {
        vtkWarningMacro(<< untangled.After << " of the mesh's faces stay folded over in UV");
      }
    }
    if (this->ComputeFoldOvers)
    {
      folds = pointdetail::CountFoldOvers(points, normals, result.UV);
    }
  }
  catch (const pointdetail::Cancelled&)
  {
    return 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }

  output->ShallowCopy(input);
  vtkPointData* pd = output->GetPointData();
  vtkSmartPointer<vtkDataArray> uv = MakeArray(UVName, result.UV);
  pd->AddArray(uv);
  pd->SetTCoords(uv);
  vtkNew<vtkUnsignedCharArray> simplified;
  simplified->SetName(SimplifiedName);
  simplified->SetNumberOfValues(static_cast<vtkIdType>(result.Simplified.size()));
  for (std::size_t i = 0; i < result.Simplified.size(); ++i)
  {
    simplified->SetValue(static_cast<vtkIdType>(i), static_cast<unsigned char>(result.Simplified[i]));
  }
  pd->AddArray(simplified);

  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkIdTypeArray> corners;
  corners->SetName("Corners");
  for (pointdetail::Index c : result.Corners)
  {
    corners->InsertNextValue(boundary[c]);
  }
  fd->AddArray(corners);
  vtkNew<vtkIdTypeArray> solved;
  solved->SetName("SolvedPointCount");
  solved->InsertNextValue(result.SolvedPointCount);
  fd->AddArray(solved);
  for (const auto& [name, value] : { std::pair<const char*, pointdetail::Index>{ "FoldedFacesBefore", untangled.Before },
         { "FoldedFacesAfter", untangled.After } })
  {
    vtkNew<vtkIdTypeArray> faces;
    faces->SetName(name);
    faces->InsertNextValue(static_cast<vtkIdType>(value));
    fd->AddArray(faces);
  }
  if (this->ComputeFoldOvers)
  {
    vtkNew<vtkIdTypeArray> count;
    count->SetName("FoldOverCount");
    count->InsertNextValue(folds.Flipped);
    fd->AddArray(count);
    vtkNew<vtkIdTypeArray> triangles;
    triangles->SetName("FoldOverTriangles");
    triangles->InsertNextValue(folds.Triangles);
    fd->AddArray(triangles);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMeshlessParameterization::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "SimplifiedPointCount: " << this->SimplifiedPointCount << "\n";
  os << indent << "ParameterBounds: " << this->ParameterBounds[0] << " " << this->ParameterBounds[1]
     << " " << this->ParameterBounds[2] << " " << this->ParameterBounds[3] << "\n";
  os << indent << "Corners: " << this->Corners[0] << " " << this->Corners[1] << " "
     << this->Corners[2] << " " << this->Corners[3] << "\n";
  os << indent << "ComputeFoldOvers: " << this->ComputeFoldOvers << "\n";
}
