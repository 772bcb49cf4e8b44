#include "vtkGeometricDetailMapping.h"

#include "DetailMapping.h"
#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

// What an incremental update needs from the previous one: the inputs it came from (by
// modification time), the lattice it mapped onto, and its result.
struct vtkGeometricDetailMapping::Cache
{
  vtkMTimeType PointsTime = 0;
  vtkPolyData* PointsInput = nullptr;
  double Scale = 0.0;
  pointdetail::Points2 UV;
  pointdetail::Points3 Detail;
  pointdetail::Points3 NormalCoefficients;
  pointdetail::BSplineLattice Lattice;
  pointdetail::Points3 Points;
  pointdetail::Points3 Normals;
  std::unique_ptr<pointdetail::DetailMapping> Mapping;
  // the output arrays, kept so that an incremental update writes only the points it moved
  vtkSmartPointer<vtkPoints> OutputPoints;
  vtkSmartPointer<vtkDataArray> OutputNormals;

  // Points and Normals into the output arrays: made anew, or only the points `moved` in place
  // (copying a million points and normals per edit would cost more than the edit)
  void WriteOutputArrays(const std::vector<pointdetail::Index>* moved)
  {
    if (!moved)
    {
      this->OutputPoints = vtkPointDetailData::MakePoints(this->Points);
      this->OutputNormals =
        vtkPointDetailData::MakeFloatArray(vtkPointDetailArrays::NormalsName(), this->Normals);
      return;
    }
    double* points = vtkDoubleArray::SafeDownCast(this->OutputPoints->GetData())->GetPointer(0);
    float* normals = vtkFloatArray::SafeDownCast(this->OutputNormals)->GetPointer(0);
    for (pointdetail::Index i : *moved)
    {
      for (int c = 0; c < 3; ++c)
      {
        points[3 * i + c] = this->Points[i][c];
        normals[3 * i + c] = static_cast<float>(this->Normals[i][c]);
      }
    }
    this->OutputPoints->Modified();
    this->OutputNormals->Modified();
  }
};

vtkStandardNewMacro(vtkGeometricDetailMapping);

vtkGeometricDetailMapping::vtkGeometricDetailMapping()
{
  this->SetNumberOfInputPorts(2);
}

vtkGeometricDetailMapping::~vtkGeometricDetailMapping() = default;

int vtkGeometricDetailMapping::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkGeometricDetailMapping::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  const vtkSmartPointer<vtkPolyData> latticeInput = vtkPointDetailParallel::Shared(
    this->DistributedController(), vtkPolyData::GetData(inputVector[1]));
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  vtkMultiProcessController* controller = this->DistributedController();
  if (vtkPointDetailParallel::EmptyPiece(controller, input))
  {
    // this process's piece of a split patch is empty; it still takes part in the agreement
    vtkPointDetailParallel::AllAgree(controller, true);
    output->ShallowCopy(input);
    return 1;
  }
  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::BSplineLattice lattice;
  // the point data is read again only when input 0 changed
  const bool samePoints = input && this->Cached && this->Cached->PointsInput == input &&
    this->Cached->PointsTime == input->GetMTime();
  auto read = [&]() {
    if (!input || input->GetNumberOfPoints() == 0)
    {
      error = "the input has no points";
      return false;
    }
    if (!ReadLattice(latticeInput, lattice, error))
    {
      return false;
    }
    if (samePoints)
    {
      return true;
    }
    auto cache = std::make_unique<Cache>();
    const vtkIdType n = input->GetNumberOfPoints();
    if (!ReadVectors(input->GetPointData(), vtkPointDetailArrays::UVName(), n, cache->UV, error) ||
      !ReadVectors(
        input->GetPointData(), vtkPointDetailArrays::DetailName(), n, cache->Detail, error) ||
      (input->GetPointData()->GetArray(vtkPointDetailArrays::DetailNormalName()) &&
        !ReadVectors(input->GetPointData(), vtkPointDetailArrays::DetailNormalName(), n,
          cache->NormalCoefficients, error)))
    {
      this->Cached.reset();
      return false;
    }
    cache->PointsInput = input;
    cache->PointsTime = input->GetMTime();
    this->Cached = std::move(cache);
    return true;
  };
  // split over processes, one that cannot read fails them all (the next collective step
  // would wait for it)
  const bool ok = read();
  if (!vtkPointDetailParallel::AllAgree(controller, ok))
  {
    vtkErrorMacro(<< (ok ? std::string("another process could not read its piece") : error));
    return 0;
  }
  Cache& cache = *this->Cached;

  std::size_t updated = 0;
  std::vector<pointdetail::Index> moved;
  bool incremental = false;
  const bool computed = CallCore(this, [&] {
    if (!cache.Mapping)
    {
      cache.Mapping = std::make_unique<pointdetail::DetailMapping>(
        cache.UV, cache.Detail, cache.NormalCoefficients);
    }
    incremental = this->IncrementalUpdate && samePoints && cache.Scale == this->DetailScale &&
      cache.Lattice.SameShape(lattice) && cache.Points.size() == cache.UV.size() &&
      cache.OutputPoints;
    if (incremental)
    {
      updated = cache.Mapping->Update(
        cache.Lattice, lattice, this->DetailScale, cache.Points, &cache.Normals, &moved);
    }
    else
    {
      cache.Mapping->Map(lattice, this->DetailScale, cache.Points, &cache.Normals);
      updated = cache.Points.size();
    }
    cache.Lattice = lattice;
    cache.Scale = this->DetailScale;
  });
  if (!computed)
  {
    this->Cached.reset();
    return 0;
  }

  cache.WriteOutputArrays(incremental ? &moved : nullptr);
  output->ShallowCopy(input);
  output->SetPoints(cache.OutputPoints);
  output->GetPointData()->SetNormals(cache.OutputNormals);
  vtkNew<vtkIdTypeArray> count;
  count->SetName(vtkPointDetailArrays::UpdatedPointCountName());
  count->InsertNextValue(static_cast<vtkIdType>(updated));
  output->GetFieldData()->AddArray(count);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkGeometricDetailMapping::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DetailScale: " << this->DetailScale << "\n";
  os << indent << "IncrementalUpdate: " << this->IncrementalUpdate << "\n";
}
