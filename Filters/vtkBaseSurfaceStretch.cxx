#include "vtkBaseSurfaceStretch.h"

#include "HandleStretch.h"
#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <cmath>

vtkStandardNewMacro(vtkBaseSurfaceStretch);

vtkBaseSurfaceStretch::vtkBaseSurfaceStretch()
{
  this->SetNumberOfInputPorts(2);
}

int vtkBaseSurfaceStretch::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkBaseSurfaceStretch::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkPolyData> latticeInput = vtkPointDetailParallel::Shared(
    this->DistributedController(), vtkPolyData::GetData(inputVector[0]));
  const vtkSmartPointer<vtkPolyData> pathInput = vtkPointDetailParallel::Shared(
    this->DistributedController(), vtkPolyData::GetData(inputVector[1]));
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::BSplineLattice lattice;
  pointdetail::Points3 path;
  if (!ReadLattice(latticeInput, lattice, error) ||
    (pathInput && !ReadPoints(pathInput, path, error)))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  pointdetail::StretchOptions options;
  if (!FindHandle(lattice, this->HandlePoint, this->Radius, options.Handle, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  pointdetail::BSplineLattice stretched;
  const bool computed = CallCore(this, [&] {
    options.Radius = this->Radius;
    options.Falloff = this->Falloff;
    options.Coarsening = EditLevel(lattice, this->Level, this->Falloff * this->Radius);
    stretched = path.empty() ? pointdetail::StretchAtHandle(lattice, options,
                                 pointdetail::Vector3(this->Move[0], this->Move[1], this->Move[2]))
                             : pointdetail::StretchAlongPath(lattice, options, path);
  });
  if (!computed)
  {
    return 0;
  }
  WriteEditedLattice(latticeInput, stretched, options.Handle, options.Coarsening, output);
  return 1;
}

void vtkBaseSurfaceStretch::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HandlePoint: " << this->HandlePoint[0] << " " << this->HandlePoint[1] << " "
     << this->HandlePoint[2] << "\n";
  os << indent << "Move: " << this->Move[0] << " " << this->Move[1] << " " << this->Move[2] << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Falloff: " << this->Falloff << "\n";
  os << indent << "Level: " << this->Level << "\n";
}
