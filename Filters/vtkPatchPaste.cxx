#include "vtkPatchPaste.h"

#include "PatchPaste.h"
#include "vtkPointDetailData.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>

vtkStandardNewMacro(vtkPatchPaste);

vtkPatchPaste::vtkPatchPaste()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
}

int vtkPatchPaste::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkPatchPaste::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Whole && this->DistributedController())
  {
    // split over processes: the inputs are gathered (they are patches, small next to the cloud),
    // computed whole alike everywhere, and each process keeps its own points
    return this->RequestWhole(request, inputVector, outputVector, { 0, 1 }, { 2 }, { 0, ByOwner });
  }
  vtkPolyData* patchInput = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* hostInput = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* latticeInput = vtkPolyData::GetData(inputVector[2]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* hostOutput = vtkPolyData::GetData(outputVector, 1);
  if (!hostInput || !latticeInput)
  {
    vtkErrorMacro(
      << "vtkPatchPaste needs the host surface (input 1) and its base surface lattice (input 2)");
    return 0;
  }

  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::Points3 patch, normals, host;
  pointdetail::Points2 hostUV;
  pointdetail::BSplineLattice lattice;
  if (!ReadPoints(patchInput, patch, error) || !ReadNormals(patchInput, normals, error) ||
    !ReadPoints(hostInput, host, error) ||
    !ReadVectors(hostInput->GetPointData(), vtkPointDetailArrays::UVName(),
      hostInput->GetNumberOfPoints(), hostUV, error) ||
    !ReadLattice(latticeInput, lattice, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  pointdetail::PatchPasteOptions options;
  options.SearchRadiusFactor = this->SearchRadiusFactor;
  options.CoverageRadius = this->CoverageRadius;
  options.CoverageGap = this->CoverageGap * M_PI / 180.0;
  options.CoverageAngle = this->CoverageAngle * M_PI / 180.0;
  options.Extraction.DomainMargin = this->DomainMargin;
  pointdetail::PatchPasteResult result;
  const bool computed = CallCore(this, [&] {
    result =
      pointdetail::PastePatch(lattice, host, hostUV, patch, normals, options, MakeProgress(this));
  });
  if (!computed)
  {
    return 0;
  }

  output->ShallowCopy(patchInput);
  vtkPointData* pd = output->GetPointData();
  if (vtkAbstractArray* ids = pd->GetAbstractArray(vtkPointDetailArrays::OriginalIdsName()))
  {
    // the pasted points' ids are their source's, not the host's: kept under another name, so
    // that a write-back cannot put them onto unrelated host points
    pd->AddArray(AsSourceOriginalIds(ids));
    pd->RemoveArray(vtkPointDetailArrays::OriginalIdsName());
  }
  pd->AddArray(MakeArray(vtkPointDetailArrays::UVName(), result.Detail.UV));
  pd->AddArray(MakeArray(vtkPointDetailArrays::DetailName(), result.Detail.Detail));
  if (!result.Detail.NormalCoefficients.empty())
  {
    pd->AddArray(
      MakeArray(vtkPointDetailArrays::DetailNormalName(), result.Detail.NormalCoefficients));
  }
  else
  {
    pd->RemoveArray(
      vtkPointDetailArrays::DetailNormalName()); // one over another surface would be wrong here
  }
  vtkNew<vtkDoubleArray> plane;
  plane->SetName("ReferencePlane");
  plane->SetNumberOfComponents(6);
  const auto& o = result.Plane.Origin;
  const auto& n = result.Plane.Normal;
  plane->InsertNextTuple6(o.x(), o.y(), o.z(), n.x(), n.y(), n.z());
  output->GetFieldData()->AddArray(plane);
  vtkNew<vtkIdTypeArray> covered;
  covered->SetName(vtkPointDetailArrays::CoveredHostPointsName());
  covered->InsertNextValue(static_cast<vtkIdType>(result.CoveredCount));
  output->GetFieldData()->AddArray(covered);
  vtkNew<vtkDoubleArray> spacing;
  spacing->SetName("PatchSpacing");
  spacing->InsertNextValue(result.PatchSpacing);
  output->GetFieldData()->AddArray(spacing);

  pointdetail::IndexList kept;
  kept.reserve(host.size() - result.CoveredCount);
  for (std::size_t i = 0; i < host.size(); ++i)
  {
    if (!result.Covered[i])
    {
      kept.push_back(static_cast<pointdetail::Index>(i));
    }
  }
  ExtractPoints(hostInput, kept, hostOutput);
  hostOutput->GetFieldData()->PassData(hostInput->GetFieldData()); // (a scan's header)
  return 1;
}

void vtkPatchPaste::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SearchRadiusFactor: " << this->SearchRadiusFactor << "\n";
  os << indent << "CoverageRadius: " << this->CoverageRadius << "\n";
  os << indent << "CoverageGap: " << this->CoverageGap << "\n";
  os << indent << "CoverageAngle: " << this->CoverageAngle << "\n";
  os << indent << "DomainMargin: " << this->DomainMargin << "\n";
}
