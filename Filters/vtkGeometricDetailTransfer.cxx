#include "vtkGeometricDetailTransfer.h"

#include "DetailTransfer.h"
#include "KdTree.h"
#include "vtkPointDetailData.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>

#include <cstring>
#include <vtkPolyData.h>

#include <cmath>

vtkStandardNewMacro(vtkGeometricDetailTransfer);

vtkGeometricDetailTransfer::vtkGeometricDetailTransfer()
{
  this->SetNumberOfInputPorts(4);
  this->SetNumberOfOutputPorts(2);
  this->Smoothing = pointdetail::DefaultTransferSmoothing;
}

int vtkGeometricDetailTransfer::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port < 2 ? "vtkPolyData" : "vtkPointSet");
  if (port >= 2)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
// the patch points nearest to feature points, each within `tolerance`
bool FeaturePoints(vtkPointSet* features, const char* which, const pointdetail::Points3& patch,
  double tolerance, pointdetail::IndexList& result, std::string& error)
{
  result.clear();
  if (!features)
  {
    return true;
  }
  pointdetail::Points3 points;
  if (features->GetNumberOfPoints() > 0 && !vtkPointDetailData::ReadPoints(features, points, error))
  {
    error = std::string(which) + " features: " + error;
    return false;
  }
  const pointdetail::KdTree<3> tree(patch);
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    const auto nearest = tree.Nearest(points[k]);
    const double distance = std::sqrt(nearest.SquaredDistance);
    if (!(distance <= tolerance))
    {
      error = std::string(which) + " feature point " + std::to_string(k) + " is not on the " +
        which + " patch: it is " + std::to_string(distance) +
        " from it (more than FeatureTolerance allows, " + std::to_string(tolerance) + ")";
      return false;
    }
    result.push_back(nearest.Index);
  }
  return true;
}

} // namespace

namespace
{
// The source points' own arrays (a scan's colours, intensities, classes) on the points they
// became, one for one; their ids in the source model as SourceOriginalIds (OriginalIds would
// name points of the target's model, which they are not).
void CarrySourceArrays(vtkPointData* source, vtkIdType count, vtkPointData* output)
{
  for (int a = 0; a < source->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = source->GetAbstractArray(a);
    if (!array || array->GetNumberOfTuples() != count)
    {
      continue;
    }
    const char* name = array->GetName();
    if (name && std::strcmp(name, vtkPointDetailArrays::OriginalIdsName()) == 0)
    {
      output->AddArray(vtkPointDetailData::AsSourceOriginalIds(array));
    }
    else if (!vtkPointDetailArrays::IsStageArray(name))
    {
      output->AddArray(array);
    }
  }
}
} // namespace

int vtkGeometricDetailTransfer::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Whole && this->DistributedController())
  {
    // split over processes: the inputs are gathered (they are patches, small next to the cloud),
    // computed whole alike everywhere, and each process keeps its own points
    return this->RequestWhole(
      request, inputVector, outputVector, { 0, 1 }, { 2, 3 }, { 0, EveryProcess });
  }
  vtkPolyData* sourceInput = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* targetInput = vtkPolyData::GetData(inputVector[1]);
  vtkPointSet* sourceFeatures = vtkPointSet::GetData(inputVector[2]);
  vtkPointSet* targetFeatures = vtkPointSet::GetData(inputVector[3]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* latticeOutput = vtkPolyData::GetData(outputVector, 1);

  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::Points3 source, sourceNormals, target;
  pointdetail::Points2 sourceUV, targetUV;
  if (!sourceInput || !targetInput)
  {
    vtkErrorMacro(
      << "vtkGeometricDetailTransfer needs a source (input 0) and a target patch (input 1)");
    return 0;
  }
  if (!ReadPoints(sourceInput, source, error) || !ReadNormals(sourceInput, sourceNormals, error) ||
    !ReadVectors(sourceInput->GetPointData(), vtkPointDetailArrays::UVName(),
      sourceInput->GetNumberOfPoints(), sourceUV, error))
  {
    vtkErrorMacro(<< "source: " << error);
    return 0;
  }
  if (!ReadPoints(targetInput, target, error) ||
    !ReadVectors(targetInput->GetPointData(), vtkPointDetailArrays::UVName(),
      targetInput->GetNumberOfPoints(), targetUV, error))
  {
    vtkErrorMacro(<< "target: " << error);
    return 0;
  }
  pointdetail::DetailTransferOptions options;
  // a source feature is the foot point of the nearest source point (where its detail lies), a
  // target feature the parameter of the nearest target point
  pointdetail::IndexList targetPoints;
  if (!FeaturePoints(sourceFeatures, "source", source,
        this->FeatureTolerance * sourceInput->GetLength(), options.SourceFeaturePoints, error) ||
    !FeaturePoints(targetFeatures, "target", target,
      this->FeatureTolerance * targetInput->GetLength(), targetPoints, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  for (pointdetail::Index k : targetPoints)
  {
    options.TargetFeatures.push_back(targetUV[static_cast<std::size_t>(k)]);
  }

  options.Levels = this->NumberOfLevels;
  options.InitialSpans = this->InitialLatticeSize;
  options.Smoothing = this->Smoothing;
  options.Scale = this->DetailScale;
  pointdetail::DetailTransferResult result;
  const bool computed = CallCore(this, [&] {
    if (this->UseBelt)
    {
      options.Belt = MakeBelt(this);
    }
    result = pointdetail::TransferDetail(
      source, sourceUV, sourceNormals, target, targetUV, options, MakeProgress(this));
  });
  if (!computed)
  {
    return 0;
  }

  output->SetPoints(MakePoints(result.Points));
  AddVertexCells(output);
  vtkPointData* pd = output->GetPointData();
  CarrySourceArrays(sourceInput->GetPointData(), static_cast<vtkIdType>(result.Points.size()), pd);
  output->GetFieldData()->PassData(targetInput->GetFieldData()); // (the target's, a scan's header)
  pd->AddArray(MakeArray(vtkPointDetailArrays::UVName(), result.UV));
  pd->AddArray(MakeArray(vtkPointDetailArrays::DetailName(), result.Detail));
  pd->AddArray(MakeArray(vtkPointDetailArrays::SourceDetailName(), result.SourceDetail));
  pd->AddArray(MakeArray(vtkPointDetailArrays::TargetDetailName(), result.TargetDetail));
  vtkNew<vtkDoubleArray> weight;
  weight->SetName(vtkPointDetailArrays::BlendWeightName());
  weight->SetNumberOfValues(static_cast<vtkIdType>(result.BlendWeight.size()));
  for (std::size_t i = 0; i < result.BlendWeight.size(); ++i)
  {
    weight->SetValue(static_cast<vtkIdType>(i), result.BlendWeight[i]);
  }
  pd->AddArray(weight);
  pd->SetNormals(MakeFloatArray(vtkPointDetailArrays::NormalsName(), result.Normals));
  for (const auto& [name, value] :
    { std::pair<const char*, double>{ vtkPointDetailArrays::DetailScaleName(), result.Scale },
      { vtkPointDetailArrays::SmallestWarpJacobianName(), result.SmallestWarpJacobian } })
  {
    vtkNew<vtkDoubleArray> field;
    field->SetName(name);
    field->InsertNextValue(value);
    output->GetFieldData()->AddArray(field);
  }
  WriteLattice(result.TargetBase, latticeOutput);
  return 1;
}

void vtkGeometricDetailTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLevels: " << this->NumberOfLevels << "\n";
  os << indent << "InitialLatticeSize: " << this->InitialLatticeSize << "\n";
  os << indent << "Smoothing: " << this->Smoothing << "\n";
  os << indent << "DetailScale: " << this->DetailScale << "\n";
  os << indent << "FeatureTolerance: " << this->FeatureTolerance << "\n";
  os << indent << "UseBelt: " << this->UseBelt << "\n";
}
