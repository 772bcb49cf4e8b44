#include "vtkBaseSurfaceTwist.h"

#include "DetailExtraction.h"
#include "HandleTwist.h"
#include "vtkPointDetailData.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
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
  vtkPolyData* latticeInput = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::BSplineLattice lattice;
  if (!ReadLattice(latticeInput, lattice, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const pointdetail::Vector3 handle(this->HandlePoint[0], this->HandlePoint[1], this->HandlePoint[2]);
  if (!handle.allFinite())
  {
    vtkErrorMacro(<< "the handle point is not finite");
    return 0;
  }
  pointdetail::BSplineLattice twisted;
  pointdetail::TwistOptions options;
  try
  {
    options.Handle = pointdetail::NearestParameter(lattice, handle);
    const double distance = (lattice.Evaluate(options.Handle.x(), options.Handle.y()) - handle).norm();
    if (distance > this->Radius)
    {
      vtkErrorMacro(<< "the handle is not on the patch: it is " << distance
                    << " from the base surface, more than the twist's radius " << this->Radius);
      return 0;
    }
    options.Angle = this->Angle * M_PI / 180.0;
    options.Radius = this->Radius;
    options.Falloff = this->Falloff;
    options.Axis = pointdetail::Vector3(this->Axis[0], this->Axis[1], this->Axis[2]);
    twisted = pointdetail::TwistAroundHandle(lattice, options);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  output->ShallowCopy(latticeInput);
  UpdateLatticePoints(twisted, output);
  vtkNew<vtkDoubleArray> uv;
  uv->SetName("HandleUV");
  uv->SetNumberOfComponents(2);
  uv->InsertNextTuple2(options.Handle.x(), options.Handle.y());
  output->GetFieldData()->AddArray(uv);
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
  os << indent << "Axis: " << this->Axis[0] << " " << this->Axis[1] << " " << this->Axis[2] << "\n";
}
