#include "vtkGeometricDetailMix.h"

#include "DetailMixing.h"
#include "vtkPointDetailData.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkGeometricDetailMix);

vtkGeometricDetailMix::vtkGeometricDetailMix()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
  this->Smoothing = pointdetail::DefaultTransferSmoothing;
}

int vtkGeometricDetailMix::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkGeometricDetailMix::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Whole && this->DistributedController())
  {
    // split over processes: the inputs are gathered (they are patches, small next to the cloud),
    // computed whole alike everywhere, and each process keeps its own points
    return this->RequestWhole(
      request, inputVector, outputVector, { 0, 1, 2 }, {}, { 0, EveryProcess });
  }
  using namespace vtkPointDetailData;
  const char* names[3] = { "target", "first source", "second source" };
  pointdetail::Points3 points[3];
  pointdetail::Points2 uv[3];
  for (int k = 0; k < 3; ++k)
  {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[k]);
    std::string error;
    if (!input)
    {
      vtkErrorMacro(
        << "vtkGeometricDetailMix needs a target (input 0) and two sources (inputs 1 and 2)");
      return 0;
    }
    if (!ReadPoints(input, points[k], error) ||
      !ReadVectors(input->GetPointData(), vtkPointDetailArrays::UVName(),
        input->GetNumberOfPoints(), uv[k], error))
    {
      vtkErrorMacro(<< names[k] << ": " << error);
      return 0;
    }
  }
  pointdetail::DetailMixOptions options;
  options.Levels = this->NumberOfLevels;
  options.InitialSpans = this->InitialLatticeSize;
  options.Smoothing = this->Smoothing;
  options.Weight = this->Weight;
  options.FirstScale = this->FirstDetailScale;
  options.SecondScale = this->SecondDetailScale;
  pointdetail::DetailMixResult result;
  const bool computed = CallCore(this, [&] {
    result = pointdetail::MixDetails(
      points[0], uv[0], points[1], uv[1], points[2], uv[2], options, MakeProgress(this));
  });
  if (!computed)
  {
    return 0;
  }

  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(vtkPolyData::GetData(inputVector[0]));
  output->SetPoints(MakePoints(result.Points));
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(MakeArray(vtkPointDetailArrays::UVName(), result.UV));
  pd->AddArray(MakeArray(vtkPointDetailArrays::DetailName(), result.Detail));
  pd->RemoveArray(
    vtkPointDetailArrays::DetailNormalName()); // the target's own: its detail gave way to the mix
  pd->AddArray(MakeArray(vtkPointDetailArrays::FirstDetailName(), result.FirstDetail));
  pd->AddArray(MakeArray(vtkPointDetailArrays::SecondDetailName(), result.SecondDetail));
  pd->SetNormals(MakeFloatArray(vtkPointDetailArrays::NormalsName(), result.Normals));
  for (const auto& [name, value] :
    { std::pair<const char*, double>{
        vtkPointDetailArrays::FirstDetailScaleName(), result.FirstScale },
      { vtkPointDetailArrays::SecondDetailScaleName(), result.SecondScale } })
  {
    vtkNew<vtkDoubleArray> field;
    field->SetName(name);
    field->InsertNextValue(value);
    output->GetFieldData()->AddArray(field);
  }
  WriteLattice(result.TargetBase, vtkPolyData::GetData(outputVector, 1));
  return 1;
}

void vtkGeometricDetailMix::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "InitialLatticeSize: " << this->InitialLatticeSize << "\n";
  os << indent << "Smoothing: " << this->Smoothing << "\n";
  os << indent << "Weight: " << this->Weight << "\n";
  os << indent << "FirstDetailScale: " << this->FirstDetailScale << "\n";
  os << indent << "SecondDetailScale: " << this->SecondDetailScale << "\n";
}
