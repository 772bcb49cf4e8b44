#include "vtkPointDetailParallel.h"

#include <vtkCommunicator.h>
#include <vtkMultiProcessController.h>

#include <vector>

namespace vtkPointDetailParallel
{

bool IsDistributed(vtkMultiProcessController* controller)
{
  return controller && controller->GetNumberOfProcesses() > 1;
}

bool AllAgree(vtkMultiProcessController* controller, bool ok)
{
  if (!IsDistributed(controller))
  {
    return ok;
  }
  int mine = ok ? 1 : 0;
  int all = 0;
  controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  return all == 1;
}

pointdetail::SumAcrossProcesses Summation(vtkMultiProcessController* controller)
{
  if (!IsDistributed(controller))
  {
    return nullptr;
  }
  return [controller](std::vector<double>& sums) {
    std::vector<double> totals(sums.size());
    controller->AllReduce(sums.data(), totals.data(), static_cast<vtkIdType>(sums.size()), vtkCommunicator::SUM_OP);
    sums.swap(totals);
  };
}

void Minimum(vtkMultiProcessController* controller, double* values, int count)
{
  if (!IsDistributed(controller))
  {
    return;
  }
  std::vector<double> mine(values, values + count);
  controller->AllReduce(mine.data(), values, count, vtkCommunicator::MIN_OP);
}

} // namespace vtkPointDetailParallel
