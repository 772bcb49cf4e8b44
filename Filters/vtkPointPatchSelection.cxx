#include "vtkPointPatchSelection.h"

#include "Error.h"
#include "GeodesicPatchSelection.h"
#include "vtkPointDetailData.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkStandardNewMacro(vtkPointPatchSelection);

vtkPointPatchSelection::vtkPointPatchSelection() = default;

vtkPointPatchSelection::~vtkPointPatchSelection()
{
  this->SetSelectionArrayName(nullptr);
}

int vtkPointPatchSelection::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkPointPatchSelection::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::Points3 points;
  pointdetail::Points3 normals;
  if (!ReadPoints(input, points, error) || !ReadNormals(input, normals, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  pointdetail::PatchSelectionOptions options;
  options.SeedPoint =
    pointdetail::Vector3(this->SeedPoint[0], this->SeedPoint[1], this->SeedPoint[2]);
  options.Radius = this->Radius;
  options.NumberOfNeighbors = this->NumberOfNeighbors;
  if (this->SelectionArrayName && *this->SelectionArrayName)
  {
    if (!ReadMask(input->GetPointData(), this->SelectionArrayName, input->GetNumberOfPoints(),
          options.Marked, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    if (std::find(options.Marked.begin(), options.Marked.end(), 1) == options.Marked.end())
    {
      vtkErrorMacro(<< "no point is marked in the point array \"" << this->SelectionArrayName
                    << "\" (all its values are zero)");
      return 0;
    }
  }

  pointdetail::PatchSelection patch;
  std::string firstFailure;
  for (int attempt = 0;; ++attempt)
  {
    try
    {
      patch = pointdetail::SelectGeodesicPatch(points, normals, options, MakeProgress(this, 0.0, 0.9));
      break;
    }
    catch (const pointdetail::Cancelled&)
    {
      return 0;
    }
    catch (const pointdetail::RimNotClosed& e)
    {
      // a sparse or stretched sampling: a wider neighbourhood may see the rim close
      if (firstFailure.empty())
      {
        firstFailure = e.what();
      }
      const int wider = std::min(100, options.NumberOfNeighbors * 8 / 5);
      if (!this->WidenNeighborhood || attempt == 2 || wider == options.NumberOfNeighbors)
      {
        vtkErrorMacro(<< firstFailure);
        return 0;
      }
      options.NumberOfNeighbors = wider;
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what());
      return 0;
    }
  }
  if (options.NumberOfNeighbors != this->NumberOfNeighbors)
  {
    vtkWarningMacro(<< "with " << this->NumberOfNeighbors << " neighbours " << firstFailure << "; with "
                    << options.NumberOfNeighbors << " the patch is disk-like");
  }

  ExtractPoints(input, patch.PatchIds, output);
  if (input->GetNumberOfCells() == 0)
  {
    AddVertexCells(output);
  }

  const vtkIdType count = static_cast<vtkIdType>(patch.PatchIds.size());
  vtkNew<vtkIdTypeArray> originalIds;
  originalIds->SetName(OriginalIdsName);
  originalIds->SetNumberOfTuples(count);
  vtkNew<vtkIntArray> boundaryIndex;
  boundaryIndex->SetName(BoundaryIndexName);
  boundaryIndex->SetNumberOfTuples(count);
  vtkNew<vtkDoubleArray> distance;
  distance->SetName("GeodesicDistance");
  distance->SetNumberOfTuples(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    originalIds->SetValue(i, static_cast<vtkIdType>(patch.PatchIds[static_cast<std::size_t>(i)]));
    boundaryIndex->SetValue(i, -1);
    distance->SetValue(i, patch.GeodesicDistance[static_cast<std::size_t>(i)]);
  }
  for (std::size_t b = 0; b < patch.BoundaryLoop.size(); ++b)
  {
    boundaryIndex->SetValue(static_cast<vtkIdType>(patch.BoundaryLoop[b]), static_cast<int>(b));
  }
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(originalIds);
  pd->AddArray(boundaryIndex);
  pd->AddArray(distance);
  pd->SetNormals(MakeFloatArray(NormalsName, patch.Normals));

  output->GetFieldData()->PassData(input->GetFieldData());
  vtkNew<vtkIdTypeArray> seed;
  seed->SetName("SeedId");
  seed->InsertNextValue(static_cast<vtkIdType>(patch.SeedId));
  output->GetFieldData()->AddArray(seed);
  vtkNew<vtkIntArray> neighbours;
  neighbours->SetName("NumberOfNeighborsUsed");
  neighbours->InsertNextValue(options.NumberOfNeighbors);
  output->GetFieldData()->AddArray(neighbours);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPointPatchSelection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SeedPoint: " << this->SeedPoint[0] << " " << this->SeedPoint[1] << " "
     << this->SeedPoint[2] << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "WidenNeighborhood: " << this->WidenNeighborhood << "\n";
  os << indent
     << "SelectionArrayName: " << (this->SelectionArrayName ? this->SelectionArrayName : "(none)")
     << "\n";
}
