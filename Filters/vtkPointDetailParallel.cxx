#include "vtkPointDetailParallel.h"

#include "vtkPointDetailData.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommunicator.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <unordered_map>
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

namespace
{
// the number a point goes by across processes: OriginalIds, else global ids (null: none)
vtkDataArray* PointNumbers(vtkPolyData* points)
{
  vtkDataArray* ids = points->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName());
  return ids ? ids : points->GetPointData()->GetGlobalIds();
}

// `all` without the points that `copied` marks, every cell using the owner of a copy
// (`owner[i]`: the point of `all` that point i stands for)
vtkSmartPointer<vtkPolyData> WithoutCopies(
  vtkPolyData* all, const std::vector<char>& copied, const std::vector<vtkIdType>& owner)
{
  const vtkIdType n = all->GetNumberOfPoints();
  std::vector<vtkIdType> renumbered(static_cast<std::size_t>(n), -1);
  vtkNew<vtkIdList> from;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!copied[static_cast<std::size_t>(i)])
    {
      renumbered[static_cast<std::size_t>(i)] = from->GetNumberOfIds();
      from->InsertNextId(i);
    }
  }
  auto merged = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(all->GetPoints()->GetDataType());
  all->GetPoints()->GetPoints(from, points);
  merged->SetPoints(points);
  merged->GetPointData()->CopyAllocate(all->GetPointData(), from->GetNumberOfIds());
  merged->GetPointData()->CopyData(all->GetPointData(), from, vtkIdType(0));
  merged->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  merged->GetCellData()->ShallowCopy(all->GetCellData());
  merged->GetFieldData()->ShallowCopy(all->GetFieldData());
  vtkCellArray* sources[4] = { all->GetVerts(), all->GetLines(), all->GetPolys(),
    all->GetStrips() };
  vtkSmartPointer<vtkCellArray> results[4];
  std::vector<vtkIdType> cell;
  for (int type = 0; type < 4; ++type)
  {
    results[type] = vtkSmartPointer<vtkCellArray>::New();
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    for (sources[type]->InitTraversal(); sources[type]->GetNextCell(count, ids);)
    {
      cell.resize(static_cast<std::size_t>(count));
      for (vtkIdType j = 0; j < count; ++j)
      {
        cell[static_cast<std::size_t>(j)] =
          renumbered[static_cast<std::size_t>(owner[static_cast<std::size_t>(ids[j])])];
      }
      results[type]->InsertNextCell(count, cell.data());
    }
  }
  merged->SetVerts(results[0]);
  merged->SetLines(results[1]);
  merged->SetPolys(results[2]);
  merged->SetStrips(results[3]);
  return merged;
}
} // namespace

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
  std::vector<char> copied; // over the appended points, in their order
  std::vector<std::int64_t> numbers;
  bool numbered = true;
  for (const auto& p : pieces)
  {
    auto* poly = vtkPolyData::SafeDownCast(p);
    if (poly && poly->GetNumberOfPoints() > 0)
    {
      append->AddInputData(poly);
      const std::vector<char> copies = CopiedPoints(poly);
      copied.insert(copied.end(), copies.begin(), copies.end());
      vtkDataArray* ids = PointNumbers(poly);
      numbered = numbered && ids;
      for (vtkIdType i = 0; ids && i < poly->GetNumberOfPoints(); ++i)
      {
        numbers.push_back(static_cast<std::int64_t>(ids->GetTuple1(i)));
      }
    }
  }
  if (append->GetNumberOfInputConnections(0) == 0)
  {
    return piece;
  }
  append->Update();
  auto all = vtkSmartPointer<vtkPolyData>::New();
  all->ShallowCopy(append->GetOutput());
  if (!numbered || std::find(copied.begin(), copied.end(), 1) == copied.end())
  {
    return all; // (copies without numbers cannot be matched with their owners: they stay)
  }
  std::unordered_map<std::int64_t, vtkIdType> owners;
  for (std::size_t i = 0; i < copied.size(); ++i)
  {
    if (!copied[i])
    {
      owners.emplace(numbers[i], static_cast<vtkIdType>(i));
    }
  }
  std::vector<vtkIdType> owner(copied.size());
  for (std::size_t i = 0; i < copied.size(); ++i)
  {
    const auto at = copied[i] ? owners.find(numbers[i]) : owners.end();
    owner[i] = at != owners.end() ? at->second : static_cast<vtkIdType>(i);
    copied[i] = copied[i] && at != owners.end(); // an orphan copy stands for itself
  }
  return WithoutCopies(all, copied, owner);
}

std::vector<char> CopiedPoints(vtkPolyData* points)
{
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  std::vector<char> copied(static_cast<std::size_t>(n), 0);
  vtkUnsignedCharArray* ghosts = n > 0 ? points->GetPointGhostArray() : nullptr;
  for (vtkIdType i = 0; ghosts && i < n && i < ghosts->GetNumberOfTuples(); ++i)
  {
    copied[static_cast<std::size_t>(i)] =
      (ghosts->GetValue(i) & vtkDataSetAttributes::DUPLICATEPOINT) != 0;
  }
  return copied;
}

void MarkCopiedPoints(vtkPolyData* points, const std::vector<char>& copied)
{
  vtkUnsignedCharArray* ghosts = points->AllocatePointGhostArray(); // (the existing one, if any)
  for (std::size_t i = 0; i < copied.size(); ++i)
  {
    const unsigned char flags = ghosts->GetValue(static_cast<vtkIdType>(i));
    ghosts->SetValue(static_cast<vtkIdType>(i),
      copied[i] ? flags | vtkDataSetAttributes::DUPLICATEPOINT
                : flags & ~vtkDataSetAttributes::DUPLICATEPOINT);
  }
}

bool PiecesHoldTheFile(
  const ControllerGroup& group, vtkPolyData* local, double total, std::string& error)
{
  vtkDataArray* record = local && local->GetNumberOfPoints() > 0
    ? local->GetFieldData()->GetArray(vtkPointDetailArrays::FilePointCountName())
    : nullptr;
  std::vector<double> recorded{ record && record->GetNumberOfTuples() > 0 ? -record->GetTuple1(0)
                                                                          : 0.0 };
  group.Minimum(recorded); // (the largest record)
  if (-recorded[0] <= total)
  {
    return true;
  }
  error = "the pieces hold " + std::to_string(static_cast<std::int64_t>(total)) + " of the " +
    std::to_string(static_cast<std::int64_t>(-recorded[0])) + " points the file has (field data " +
    vtkPointDetailArrays::FilePointCountName() +
    "): a process lost its piece on the way (ParaView's " +
    "RedistributeDataSet does on an expat that defers reparsing; use PointSetRedistribution)";
  return false;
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
    this->Controller->AllReduce(
      values.data(), totals.data(), static_cast<vtkIdType>(values.size()), vtkCommunicator::SUM_OP);
    values.swap(totals);
  }
}

void ControllerGroup::Minimum(std::vector<double>& values) const
{
  if (this->Size() > 1)
  {
    std::vector<double> smallest(values.size());
    this->Controller->AllReduce(values.data(), smallest.data(),
      static_cast<vtkIdType>(values.size()), vtkCommunicator::MIN_OP);
    values.swap(smallest);
  }
}

namespace
{
template <typename T>
std::vector<T> GatherAll(vtkMultiProcessController* controller, const std::vector<T>& values)
{
  const int size = controller->GetNumberOfProcesses();
  vtkIdType mine = static_cast<vtkIdType>(values.size());
  std::vector<vtkIdType> lengths(static_cast<std::size_t>(size)),
    offsets(static_cast<std::size_t>(size));
  controller->AllGather(&mine, lengths.data(), 1);
  vtkIdType total = 0;
  for (int r = 0; r < size; ++r)
  {
    offsets[static_cast<std::size_t>(r)] = total;
    total += lengths[static_cast<std::size_t>(r)];
  }
  std::vector<T> all(static_cast<std::size_t>(total));
  const T none{};
  controller->AllGatherV(values.empty() ? &none : values.data(), all.empty() ? nullptr : all.data(),
    mine, lengths.data(), offsets.data());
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
  static_assert(
    sizeof(long long) == sizeof(std::int64_t), "vtkIdType and the core's keys are 64 bits");
  const std::vector<long long> wide(values.begin(), values.end());
  const std::vector<long long> all = GatherAll(this->Controller, wide);
  return std::vector<std::int64_t>(all.begin(), all.end());
}

} // namespace vtkPointDetailParallel
