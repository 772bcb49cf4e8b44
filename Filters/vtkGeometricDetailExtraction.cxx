#include "vtkGeometricDetailExtraction.h"

#include "DetailExtraction.h"
#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkGeometricDetailExtraction);

vtkGeometricDetailExtraction::vtkGeometricDetailExtraction()
{
  this->SetNumberOfInputPorts(2);
}

int vtkGeometricDetailExtraction::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkGeometricDetailExtraction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  const vtkSmartPointer<vtkPolyData> latticeInput = vtkPointDetailParallel::Shared(
    this->DistributedController(), vtkPolyData::GetData(inputVector[1]));
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  if (vtkPointDetailParallel::EmptyPiece(this->DistributedController(), input))
  {
    // this process's piece of a split patch is empty; it still takes part in the agreement
    vtkPointDetailParallel::AllAgree(this->DistributedController(), true);
    output->ShallowCopy(input);
    return 1;
  }
  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::Points3 points, normals;
  pointdetail::Points2 uv;
  pointdetail::BSplineLattice lattice;
  const bool read = ReadPoints(input, points, error) &&
    ReadVectors(input->GetPointData(), vtkPointDetailArrays::UVName(), input->GetNumberOfPoints(),
      uv, error) &&
    ReadNormals(input, normals, error) && ReadLattice(latticeInput, lattice, error);
  // split over processes, one that cannot read fails them all (the next collective step
  // would wait for it)
  if (!vtkPointDetailParallel::AllAgree(this->DistributedController(), read))
  {
    vtkErrorMacro(<< (read ? std::string("another process could not read its piece") : error));
    return 0;
  }

  pointdetail::DetailExtractionOptions options;
  options.ProjectToBaseSurface = this->ProjectToBaseSurface;
  options.DomainMargin = this->DomainMargin;
  pointdetail::DetailExtractionResult result;
  const bool computed = CallCore(this, [&] {
    result = pointdetail::ExtractDetail(lattice, uv, points, normals, options, MakeProgress(this));
  });
  if (!computed)
  {
    return 0;
  }
  if (result.DegenerateFrames > 0)
  {
    vtkWarningMacro(<< result.DegenerateFrames
                    << " points sit where the base surface's tangents are parallel; their detail "
                       "is only approximate");
  }

  if (result.TangentialPoints > 0)
  {
    vtkWarningMacro(<< result.TangentialPoints << " points keep a tangential part of their detail "
                    << "(up to " << result.MaximumTangentialOffset
                    << "): their foot point lies more than DomainMargin (" << this->DomainMargin
                    << ") spans outside the base surface's domain; raise DomainMargin, or fit "
                       "the base with least-squares levels, which do not shrink inside the points");
  }

  output->ShallowCopy(input);
  vtkPointData* pd = output->GetPointData();
  vtkDataArray* parameterUV = input->GetPointData()->GetArray(vtkPointDetailArrays::UVName());
  vtkSmartPointer<vtkDataArray> kept =
    vtkSmartPointer<vtkDataArray>::Take(parameterUV->NewInstance());
  kept->DeepCopy(parameterUV);
  kept->SetName(vtkPointDetailArrays::ParameterUVName());
  pd->AddArray(kept);
  pd->AddArray(MakeArray(vtkPointDetailArrays::UVName(), result.UV));
  pd->AddArray(MakeArray(vtkPointDetailArrays::DetailName(), result.Detail));
  if (!result.NormalCoefficients.empty())
  {
    pd->AddArray(MakeArray(vtkPointDetailArrays::DetailNormalName(), result.NormalCoefficients));
  }
  vtkNew<vtkDoubleArray> tangential;
  tangential->SetName("MaximumTangentialOffset");
  tangential->InsertNextValue(result.MaximumTangentialOffset);
  output->GetFieldData()->AddArray(tangential);
  vtkNew<vtkIdTypeArray> tangentialPoints;
  tangentialPoints->SetName("TangentialPoints");
  tangentialPoints->InsertNextValue(static_cast<vtkIdType>(result.TangentialPoints));
  output->GetFieldData()->AddArray(tangentialPoints);
  vtkNew<vtkIdTypeArray> degenerate;
  degenerate->SetName("DegenerateFrames");
  degenerate->InsertNextValue(static_cast<vtkIdType>(result.DegenerateFrames));
  output->GetFieldData()->AddArray(degenerate);
  return 1;
}

void vtkGeometricDetailExtraction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ProjectToBaseSurface: " << this->ProjectToBaseSurface << "\n";
  os << indent << "DomainMargin: " << this->DomainMargin << "\n";
}
