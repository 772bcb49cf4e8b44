#include "vtkGeometricDetailMapping.h"

#include "DetailMapping.h"
#include "VectorView.h"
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
// modification time) and views of their arrays, the lattice it mapped onto, and the output
// arrays it wrote, which the next edit rewrites in place where its points moved.
struct vtkGeometricDetailMapping::Cache
{
  vtkMTimeType PointsTime = 0;
  vtkPolyData* PointsInput = nullptr;
  // the input's arrays are read where they are (when they hold doubles; else a converted copy)
  // and kept alive here while the views read them
  vtkSmartPointer<vtkPointData> InputArrays;
  pointdetail::Points2 UVCopy;
  pointdetail::Points3 DetailCopy;
  pointdetail::Points3 NormalCoefficientCopy;
  pointdetail::PointsView2 UV;
  pointdetail::PointsView3 Detail;
  pointdetail::PointsView3 NormalCoefficients;
  std::unique_ptr<pointdetail::DetailMapping> Mapping;

  bool Mapped = false; // the output arrays hold the mapping onto Lattice with Scale
  double Scale = 0.0;
  pointdetail::BSplineLattice Lattice;
  vtkSmartPointer<vtkPoints> OutputPoints;
  vtkSmartPointer<vtkFloatArray> OutputNormals;

  // views of input 0's arrays, checked; false with a message
  bool Read(vtkPolyData* input, std::string& error)
  {
    using namespace vtkPointDetailData;
    const vtkIdType n = input->GetNumberOfPoints();
    vtkPointData* pd = input->GetPointData();
    if (!ViewVectors(pd, vtkPointDetailArrays::UVName(), n, this->UV, this->UVCopy, error) ||
      !ViewVectors(
        pd, vtkPointDetailArrays::DetailName(), n, this->Detail, this->DetailCopy, error) ||
      (pd->GetArray(vtkPointDetailArrays::DetailNormalName()) &&
        !ViewVectors(pd, vtkPointDetailArrays::DetailNormalName(), n, this->NormalCoefficients,
          this->NormalCoefficientCopy, error)))
    {
      return false;
    }
    this->InputArrays = vtkSmartPointer<vtkPointData>::New();
    this->InputArrays->ShallowCopy(pd);
    this->PointsInput = input;
    this->PointsTime = input->GetMTime();
    this->Mapping = std::make_unique<pointdetail::DetailMapping>(
      this->UV, this->Detail, this->NormalCoefficients);
    return true;
  }

  // the output arrays' buffers, made anew when `fresh`
  pointdetail::MappingOutput Output(bool fresh)
  {
    if (fresh)
    {
      const auto n = static_cast<vtkIdType>(this->UV.size());
      this->OutputPoints = vtkSmartPointer<vtkPoints>::New();
      this->OutputPoints->SetDataTypeToDouble();
      this->OutputPoints->SetNumberOfPoints(n);
      this->OutputNormals = vtkSmartPointer<vtkFloatArray>::New();
      this->OutputNormals->SetName(vtkPointDetailArrays::NormalsName());
      this->OutputNormals->SetNumberOfComponents(3);
      this->OutputNormals->SetNumberOfTuples(n);
    }
    else
    {
      this->OutputPoints->Modified();
      this->OutputNormals->Modified();
    }
    return { vtkDoubleArray::SafeDownCast(this->OutputPoints->GetData())->GetPointer(0), nullptr,
      this->OutputNormals->GetPointer(0) };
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
    if (!cache->Read(input, error))
    {
      this->Cached.reset();
      return false;
    }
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
  const bool computed = CallCore(this, [&] {
    const bool incremental = this->IncrementalUpdate && samePoints && cache.Mapped &&
      cache.Scale == this->DetailScale && cache.Lattice.SameShape(lattice);
    cache.Mapped = false;
    const pointdetail::MappingOutput out = cache.Output(!incremental);
    if (incremental)
    {
      updated = cache.Mapping->Update(cache.Lattice, lattice, this->DetailScale, out);
    }
    else
    {
      cache.Mapping->Map(lattice, this->DetailScale, out);
      updated = cache.UV.size();
    }
    cache.Lattice = lattice;
    cache.Scale = this->DetailScale;
    cache.Mapped = true;
  });
  if (!computed)
  {
    this->Cached.reset();
    return 0;
  }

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
