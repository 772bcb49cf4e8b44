#include "vtkGeometricDetailBlend.h"

#include "DetailBlending.h"
#include "DetailMapping.h"
#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include <vtkMultiProcessController.h>

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkGeometricDetailBlend);

vtkGeometricDetailBlend::vtkGeometricDetailBlend()
{
  this->SetNumberOfInputPorts(3);
}

int vtkGeometricDetailBlend::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkGeometricDetailBlend::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* target = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  // split over processes: the detail blended in is read by interpolation anywhere in the
  // domain, so every process gathers it whole; the lattice is small
  vtkMultiProcessController* controller = this->DistributedController();
  const vtkSmartPointer<vtkPolyData> source =
    vtkPointDetailParallel::Gathered(controller, vtkPolyData::GetData(inputVector[1]));
  const vtkSmartPointer<vtkPolyData> latticeInput =
    vtkPointDetailParallel::Shared(controller, vtkPolyData::GetData(inputVector[2]));
  if (vtkPointDetailParallel::EmptyPiece(controller, target))
  {
    // this process's piece of a split patch is empty; it still takes part in the agreement
    vtkPointDetailParallel::AllAgree(controller, true);
    output->ShallowCopy(target);
    return 1;
  }

  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::Points2 targetUV, sourceUV;
  pointdetail::Points3 targetDetail, sourceDetail, targetNormal, sourceNormal;
  pointdetail::BSplineLattice lattice;
  const vtkIdType n = target ? target->GetNumberOfPoints() : 0;
  const vtkIdType m = source ? source->GetNumberOfPoints() : 0;
  // normals are carried only when both sides carry them
  const bool withNormals = n > 0 && m > 0 &&
    target->GetPointData()->GetArray(vtkPointDetailArrays::DetailNormalName()) &&
    source->GetPointData()->GetArray(vtkPointDetailArrays::DetailNormalName());
  auto read = [&]() {
    if (n == 0)
    {
      error = "the target (input 0) has no points";
      return false;
    }
    if (m == 0)
    {
      error = "the detail to blend in (input 1) has no points";
      return false;
    }
    if (!ReadVectors(target->GetPointData(), vtkPointDetailArrays::UVName(), n, targetUV, error) ||
      !ReadVectors(
        target->GetPointData(), vtkPointDetailArrays::DetailName(), n, targetDetail, error))
    {
      error = "target: " + error;
      return false;
    }
    if (!ReadVectors(source->GetPointData(), vtkPointDetailArrays::UVName(), m, sourceUV, error) ||
      !ReadVectors(
        source->GetPointData(), vtkPointDetailArrays::DetailName(), m, sourceDetail, error))
    {
      error = "detail to blend in: " + error;
      return false;
    }
    return ReadLattice(latticeInput, lattice, error) &&
      (!withNormals ||
        (ReadVectors(target->GetPointData(), vtkPointDetailArrays::DetailNormalName(), n,
           targetNormal, error) &&
          ReadVectors(source->GetPointData(), vtkPointDetailArrays::DetailNormalName(), m,
            sourceNormal, error)));
  };
  // split over processes, one that cannot read fails them all
  const bool ok = read();
  if (!vtkPointDetailParallel::AllAgree(controller, ok))
  {
    vtkErrorMacro(<< (ok ? std::string("another process could not read its piece") : error));
    return 0;
  }

  pointdetail::DetailBlendResult blended;
  pointdetail::Points3 points, normals;
  const bool computed = CallCore(this, [&] {
    blended = pointdetail::BlendDetail(MakeBelt(this), targetUV, targetDetail, targetNormal,
      sourceUV, sourceDetail, sourceNormal, this->SourceDetailScale);
    this->UpdateProgress(0.7);
    const pointdetail::DetailMapping mapping(targetUV, blended.Detail, blended.Normal);
    mapping.Map(lattice, 1.0, points, &normals);
  });
  if (!computed)
  {
    return 0;
  }

  output->ShallowCopy(target);
  WritePoints(output, points);
  vtkPointData* pd = output->GetPointData();
  vtkDataArray* original = target->GetPointData()->GetArray(vtkPointDetailArrays::DetailName());
  vtkSmartPointer<vtkDataArray> kept = vtkSmartPointer<vtkDataArray>::Take(original->NewInstance());
  kept->DeepCopy(original);
  kept->SetName(vtkPointDetailArrays::TargetDetailName());
  pd->AddArray(kept);
  pd->AddArray(MakeArray(vtkPointDetailArrays::DetailName(), blended.Detail));
  if (withNormals)
  {
    pd->AddArray(MakeArray(vtkPointDetailArrays::DetailNormalName(), blended.Normal));
  }
  vtkNew<vtkDoubleArray> weights;
  weights->SetName(vtkPointDetailArrays::BlendWeightName());
  weights->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    weights->SetValue(i, blended.Weight[static_cast<std::size_t>(i)]);
  }
  pd->AddArray(weights);
  pd->SetNormals(MakeFloatArray(vtkPointDetailArrays::NormalsName(), normals));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkGeometricDetailBlend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SourceDetailScale: " << this->SourceDetailScale << "\n";
}
