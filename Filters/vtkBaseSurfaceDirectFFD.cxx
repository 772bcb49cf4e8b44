#include "vtkBaseSurfaceDirectFFD.h"

#include "DirectFFD.h"
#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkStandardNewMacro(vtkBaseSurfaceDirectFFD);

vtkBaseSurfaceDirectFFD::vtkBaseSurfaceDirectFFD()
{
  this->SetNumberOfInputPorts(2);
}

int vtkBaseSurfaceDirectFFD::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkBaseSurfaceDirectFFD::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkPolyData> latticeInput = vtkPointDetailParallel::Shared(
    this->DistributedController(), vtkPolyData::GetData(inputVector[0]));
  const vtkSmartPointer<vtkPolyData> constraintInput = vtkPointDetailParallel::Shared(
    this->DistributedController(), vtkPolyData::GetData(inputVector[1]));
  vtkPolyData* output = vtkPolyData::GetData(outputVector);

  using namespace vtkPointDetailData;
  std::string error;
  pointdetail::BSplineLattice lattice;
  pointdetail::Points3 targets;
  pointdetail::Points2 uv;
  if (!ReadLattice(latticeInput, lattice, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!constraintInput || constraintInput->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro(<< "no constraints: input 1 needs points (the targets) with a point array \""
                  << vtkPointDetailArrays::UVName() << "\"");
    return 0;
  }
  std::vector<char> pinned;
  const vtkIdType count = constraintInput->GetNumberOfPoints();
  if (!ReadPoints(constraintInput, targets, error) ||
    !ReadVectors(
      constraintInput->GetPointData(), vtkPointDetailArrays::UVName(), count, uv, error) ||
    (constraintInput->GetPointData()->GetArray(vtkPointDetailArrays::PinnedName()) &&
      !ReadMask(
        constraintInput->GetPointData(), vtkPointDetailArrays::PinnedName(), count, pinned, error)))
  {
    vtkErrorMacro(<< "constraints: " << error);
    return 0;
  }

  std::vector<pointdetail::SurfaceConstraint> constraints(static_cast<std::size_t>(count));
  for (std::size_t c = 0; c < constraints.size(); ++c)
  {
    constraints[c].UV = uv[c];
    const bool keep = !pinned.empty() && pinned[c];
    constraints[c].Target =
      keep && uv[c].allFinite() ? lattice.Evaluate(uv[c].x(), uv[c].y()) : targets[c];
  }
  pointdetail::BSplineLattice deformed;
  const bool computed =
    CallCore(this, [&] { deformed = pointdetail::ApplyDirectFFD(lattice, constraints); });
  if (!computed)
  {
    return 0;
  }
  double worst = 0.0;
  for (const auto& c : constraints)
  {
    worst = std::max(worst, (deformed.Evaluate(c.UV.x(), c.UV.y()) - c.Target).norm());
  }

  output->ShallowCopy(latticeInput);
  UpdateLatticePoints(deformed, output);
  vtkNew<vtkDoubleArray> residual;
  residual->SetName(vtkPointDetailArrays::MaximumConstraintErrorName());
  residual->InsertNextValue(worst);
  output->GetFieldData()->AddArray(residual);
  return 1;
}

void vtkBaseSurfaceDirectFFD::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
