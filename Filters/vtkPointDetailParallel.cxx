#include "vtkPointDetailParallel.h"

#include <vtkAppendPolyData.h>
#include <vtkCommunicator.h>
#include <vtkMultiProcessController.h>
#include <vtkPolyData.h>

#include <vector>

namespace vtkPointDetailParallel
{

bool IsDistributed(vtkMultiProcessController* controller)
{
  return controller && controller->GetNumberOfProcesses() > 1;
}

vtkSmartPointer<vtkPolyData> Shared(vtkMultiProcessController* controller, vtkPolyData* local)
{
  if (!IsDistributed(controller))
  {
    return local;
  }
  const int size = controller->GetNumberOfProcesses();
  const int rank = controller->GetLocalProcessId();
  int mine = local && local->GetNumberOfPoints() > 0 ? rank : size;
  int holder = size;
  controller->AllReduce(&mine, &holder, 1, vtkCommunicator::MIN_OP);
  if (holder == size)
  {
    return local; // nobody has it
  }
  if (local && local->GetNumberOfPoints() > 0)
  {
    // this process has its own: the same everywhere it exists (a replicated input, or a
    // lattice every process fitted alike); the holder still sends it to the others
    auto sent = vtkSmartPointer<vtkPolyData>::New();
    if (rank == holder)
    {
      sent->ShallowCopy(local);
    }
    controller->Broadcast(sent, holder);
    return local;
  }
  auto received = vtkSmartPointer<vtkPolyData>::New();
  controller->Broadcast(received, holder);
  return received;
}

bool EmptyPiece(vtkMultiProcessController* controller, vtkPolyData* local)
{
  if (!IsDistributed(controller))
  {
    return false;
  }
  const double here = local ? static_cast<double>(local->GetNumberOfPoints()) : 0.0;
  double total = 0.0;
  controller->AllReduce(&here, &total, 1, vtkCommunicator::SUM_OP);
  return here == 0.0 && total > 0.0;
}

vtkSmartPointer<vtkPolyData> Gathered(vtkMultiProcessController* controller, vtkPolyData* local)
{
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  if (local)
  {
    piece->ShallowCopy(local);
  }
  if (!IsDistributed(controller))
  {
    return piece;
  }
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  controller->AllGather(piece, pieces);
  vtkNew<vtkAppendPolyData> append;
  for (const auto& p : pieces)
  {
    auto* poly = vtkPolyData::SafeDownCast(p);
    if (poly && poly->GetNumberOfPoints() > 0)
    {
      append->AddInputData(poly);
    }
  }
  if (append->GetNumberOfInputConnections(0) == 0)
  {
    return piece;
  }
  append->Update();
  auto all = vtkSmartPointer<vtkPolyData>::New();
  all->ShallowCopy(append->GetOutput());
  return all;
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
  return [group = ControllerGroup(controller)](std::vector<double>& sums) { group.Sum(sums); };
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

int ControllerGroup::Size() const
{
  return this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
}

int ControllerGroup::Rank() const
{
  return this->Controller ? this->Controller->GetLocalProcessId() : 0;
}

void ControllerGroup::Sum(std::vector<double>& values) const
{
  if (this->Size() > 1)
  {
    std::vector<double> totals(values.size());
    this->Controller->AllReduce(values.data(), totals.data(), static_cast<vtkIdType>(values.size()), vtkCommunicator::SUM_OP);
    values.swap(totals);
  }
}

void ControllerGroup::Minimum(std::vector<double>& values) const
{
  vtkPointDetailParallel::Minimum(this->Controller, values.data(), static_cast<int>(values.size()));
}

namespace
{
template <typename T>
std::vector<T> GatherAll(vtkMultiProcessController* controller, const std::vector<T>& values)
{
  const int size = controller->GetNumberOfProcesses();
  vtkIdType mine = static_cast<vtkIdType>(values.size());
  std::vector<vtkIdType> lengths(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
  controller->AllGather(&mine, lengths.data(), 1);
  vtkIdType total = 0;
  for (int r = 0; r < size; ++r)
  {
    offsets[static_cast<std::size_t>(r)] = total;
    total += lengths[static_cast<std::size_t>(r)];
  }
  std::vector<T> all(static_cast<std::size_t>(total));
  const T none{};
  controller->AllGatherV(values.empty() ? &none : values.data(), all.empty() ? nullptr : all.data(), mine,
    lengths.data(), offsets.data());
  return all;
}
} // namespace

std::vector<double> ControllerGroup::Gather(const std::vector<double>& values) const
{
  return this->Size() > 1 ? GatherAll(this->Controller, values) : values;
}

std::vector<std::int64_t> ControllerGroup::Gather(const std::vector<std::int64_t>& values) const
{
  if (this->Size() == 1)
  {
    return values;
  }
  static_assert(sizeof(long long) == sizeof(std::int64_t), "vtkIdType and the core's keys are 64 bits");
  const std::vector<long long> wide(values.begin(), values.end());
  const std::vector<long long> all = GatherAll(this->Controller, wide);
  return std::vector<std::int64_t>(all.begin(), all.end());
}

} // namespace vtkPointDetailParallel
