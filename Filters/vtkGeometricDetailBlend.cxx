#include "vtkGeometricDetailBlend.h"

#include "BlendingFunction.h"
#include "DetailMapping.h"
#include "Error.h"
#include "Parallel.h"
#include "ParameterDomainInterpolator.h"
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
  const bool withNormals = n > 0 && m > 0 && target->GetPointData()->GetArray(DetailNormalName) &&
    source->GetPointData()->GetArray(DetailNormalName);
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
    if (!ReadVectors(target->GetPointData(), UVName, n, targetUV, error) ||
      !ReadVectors(target->GetPointData(), DetailName, n, targetDetail, error))
    {
      error = "target: " + error;
      return false;
    }
    if (!ReadVectors(source->GetPointData(), UVName, m, sourceUV, error) ||
      !ReadVectors(source->GetPointData(), DetailName, m, sourceDetail, error))
    {
      error = "detail to blend in: " + error;
      return false;
    }
    return ReadLattice(latticeInput, lattice, error) &&
      (!withNormals ||
        (ReadVectors(target->GetPointData(), DetailNormalName, n, targetNormal, error) &&
          ReadVectors(source->GetPointData(), DetailNormalName, m, sourceNormal, error)));
  };
  // split over processes, one that cannot read fails them all
  const bool ok = read();
  if (!vtkPointDetailParallel::AllAgree(controller, ok))
  {
    vtkErrorMacro(<< (ok ? std::string("another process could not read its piece") : error));
    return 0;
  }

  pointdetail::Points3 blended(static_cast<std::size_t>(n));
  pointdetail::Points3 blendedNormal(withNormals ? static_cast<std::size_t>(n) : 0);
  std::vector<double> weight(static_cast<std::size_t>(n));
  pointdetail::Points3 points, normals;
  try
  {
    const pointdetail::BlendingFunction blend = MakeBelt(this);
    const pointdetail::ParameterDomainInterpolator interpolator(sourceUV);
    this->UpdateProgress(0.3);
    pointdetail::ParallelFor(0, static_cast<std::size_t>(n), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        const double f = blend(targetUV[i]);
        weight[i] = f;
        blended[i] = targetDetail[i];
        if (withNormals)
        {
          blendedNormal[i] = targetNormal[i];
        }
        if (f > 0.0)
        {
          std::array<pointdetail::Index, 3> sites;
          std::array<double, 3> w;
          interpolator.Weights(targetUV[i], sites, w);
          pointdetail::Vector3 mapped = pointdetail::Vector3::Zero();
          pointdetail::Vector3 mappedNormal = pointdetail::Vector3::Zero();
          for (int k = 0; k < 3; ++k)
          {
            mapped += w[k] * sourceDetail[sites[k]];
            if (withNormals)
            {
              mappedNormal += w[k] * sourceNormal[sites[k]];
            }
          }
          blended[i] = (1.0 - f) * targetDetail[i] + f * this->SourceDetailScale * mapped;
          if (withNormals)
          {
            blendedNormal[i] = (1.0 - f) * targetNormal[i] + f * mappedNormal;
          }
        }
      }
    });
    this->UpdateProgress(0.7);
    const pointdetail::DetailMapping mapping(targetUV, blended, blendedNormal);
    mapping.Map(lattice, 1.0, points, &normals);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }

  output->ShallowCopy(target);
  WritePoints(output, points);
  vtkPointData* pd = output->GetPointData();
  vtkDataArray* original = target->GetPointData()->GetArray(DetailName);
  vtkSmartPointer<vtkDataArray> kept = vtkSmartPointer<vtkDataArray>::Take(original->NewInstance());
  kept->DeepCopy(original);
  kept->SetName("TargetDetail");
  pd->AddArray(kept);
  pd->AddArray(MakeArray(DetailName, blended));
  if (withNormals)
  {
    pd->AddArray(MakeArray(DetailNormalName, blendedNormal));
  }
  vtkNew<vtkDoubleArray> weights;
  weights->SetName("BlendWeight");
  weights->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    weights->SetValue(i, weight[static_cast<std::size_t>(i)]);
  }
  pd->AddArray(weights);
  pd->SetNormals(MakeFloatArray(NormalsName, normals));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkGeometricDetailBlend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SourceDetailScale: " << this->SourceDetailScale << "\n";
}
