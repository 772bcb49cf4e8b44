#include "vtkBaseSurfaceTwist.h"

#include "HandleTwist.h"
#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <cmath>

vtkStandardNewMacro(vtkBaseSurfaceTwist);

int vtkBaseSurfaceTwist::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkBaseSurfaceTwist::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkPolyData> latticeInput = vtkPointDetailParallel::Shared(
    this->DistributedController(), vtkPolyData::GetData(inputVector[0]));
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::BSplineLattice lattice;
  if (!ReadLattice(latticeInput, lattice, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  pointdetail::TwistOptions options;
  if (!FindHandle(lattice, this->HandlePoint, this->Radius, options.Handle, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  pointdetail::BSplineLattice twisted;
  const bool computed = CallCore(this, [&] {
    options.Angle = this->Angle * M_PI / 180.0;
    options.Radius = this->Radius;
    options.Falloff = this->Falloff;
    options.Coarsening = EditLevel(lattice, this->Level, this->Falloff * this->Radius);
    options.Axis = pointdetail::Vector3(this->Axis[0], this->Axis[1], this->Axis[2]);
    twisted = pointdetail::TwistAroundHandle(lattice, options);
  });
  if (!computed)
  {
    return 0;
  }
  WriteEditedLattice(latticeInput, twisted, options.Handle, options.Coarsening, output);
  return 1;
}

void vtkBaseSurfaceTwist::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HandlePoint: " << this->HandlePoint[0] << " " << this->HandlePoint[1] << " "
     << this->HandlePoint[2] << "\n";
  os << indent << "Angle: " << this->Angle << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Falloff: " << this->Falloff << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "Axis: " << this->Axis[0] << " " << this->Axis[1] << " " << this->Axis[2] << "\n";
}
