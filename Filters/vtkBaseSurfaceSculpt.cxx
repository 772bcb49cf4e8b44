#include "vtkBaseSurfaceSculpt.h"

#include "DetailExtraction.h"
#include "Error.h"
#include "StrokeSculpt.h"
#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include <Eigen/Geometry>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkBaseSurfaceSculpt);

vtkBaseSurfaceSculpt::vtkBaseSurfaceSculpt()
{
  this->SetNumberOfInputPorts(2);
}

int vtkBaseSurfaceSculpt::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkBaseSurfaceSculpt::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkPolyData> latticeInput = vtkPointDetailParallel::Shared(
    this->DistributedController(), vtkPolyData::GetData(inputVector[0]));
  const vtkSmartPointer<vtkPolyData> strokeInput = vtkPointDetailParallel::Shared(
    this->DistributedController(), vtkPolyData::GetData(inputVector[1]));
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::BSplineLattice lattice;
  pointdetail::Points3 points, vectors;
  pointdetail::Points2 uv;
  if (!ReadLattice(latticeInput, lattice, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!strokeInput || strokeInput->GetNumberOfPoints() < 2)
  {
    vtkErrorMacro(<< "the stroke (input 1) needs at least two points");
    return 0;
  }
  const vtkIdType count = strokeInput->GetNumberOfPoints();
  vtkPointData* pd = strokeInput->GetPointData();
  if (!ReadPoints(strokeInput, points, error) ||
    (pd->GetArray(vtkPointDetailArrays::UVName()) &&
      !ReadVectors(pd, vtkPointDetailArrays::UVName(), count, uv, error)) ||
    (pd->GetArray(vtkPointDetailArrays::DisplacementName()) &&
      !ReadVectors(pd, vtkPointDetailArrays::DisplacementName(), count, vectors, error)))
  {
    vtkErrorMacro(<< "stroke: " << error);
    return 0;
  }
  if (!std::isfinite(this->Strength) ||
    (this->Level < 0 && !(this->Width > 0.0 && std::isfinite(this->Width))))
  {
    vtkErrorMacro(<< "the stroke needs a finite Strength and, without a Level, a positive Width");
    return 0;
  }
  pointdetail::BSplineLattice sculpted;
  int level = this->Level;
  const bool computed = CallCore(this, [&] {
    if (uv.empty())
    {
      // a stroke drawn away from the patch would bend its nearest border: refuse it
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& p : points)
      {
        uv.push_back(pointdetail::NearestParameter(lattice, p));
        nearest = std::min(nearest, (lattice.Evaluate(uv.back().x(), uv.back().y()) - p).norm());
      }
      Eigen::AlignedBox3d box; // (of the control net: without a width, a tenth of its size)
      for (const auto& c : lattice.Points())
      {
        box.extend(c);
      }
      const double reach = this->Width > 0.0 ? this->Width : 0.1 * box.diagonal().norm();
      if (!(nearest <= reach))
      {
        throw pointdetail::Error("the stroke is not on the patch: its nearest point is " +
          std::to_string(nearest) + " from the base surface, more than the width " +
          std::to_string(reach));
      }
    }
    if (vectors.empty())
    {
      for (const auto& q : uv)
      {
        vectors.push_back(this->Strength * lattice.Sample(q.x(), q.y()).Normal());
      }
    }
    if (level < 0)
    {
      level = pointdetail::CoarseningForWidth(lattice, this->Width);
    }
    pointdetail::StrokeOptions options;
    options.Coarsening = level;
    options.EndFalloff = this->EndFalloff;
    sculpted = pointdetail::SculptAlongStroke(lattice, uv, vectors, options);
  });
  if (!computed)
  {
    return 0;
  }
  output->ShallowCopy(latticeInput);
  UpdateLatticePoints(sculpted, output);
  vtkNew<vtkIntArray> used;
  used->SetName(vtkPointDetailArrays::SculptLevelName());
  used->InsertNextValue(level);
  output->GetFieldData()->AddArray(used);
  return 1;
}

void vtkBaseSurfaceSculpt::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Strength: " << this->Strength << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "EndFalloff: " << this->EndFalloff << "\n";
}
