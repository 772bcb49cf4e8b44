#include "vtkPointDetailAlgorithm.h"

#include "vtkPointDetailParallel.h"

#include <vtkMultiProcessController.h>

vtkCxxSetObjectMacro(vtkPointDetailAlgorithm, Controller, vtkMultiProcessController);

vtkPointDetailAlgorithm::vtkPointDetailAlgorithm()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkPointDetailAlgorithm::~vtkPointDetailAlgorithm()
{
  this->SetController(nullptr);
}

vtkMultiProcessController* vtkPointDetailAlgorithm::DistributedController() const
{
  return vtkPointDetailParallel::IsDistributed(this->Controller) ? this->Controller : nullptr;
}

void vtkPointDetailAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
}
