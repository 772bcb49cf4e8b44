#include "vtkPointSetRedistribution.h"

#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include "SlabPartition.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkPointSetRedistribution);

namespace
{
constexpr int PieceTag = 93121;
constexpr const char* GlobalIdsName = "GlobalIds";

// The cells of a polydata by cell id (verts, lines, polys, strips, in VTK's order).
struct CellTable
{
  std::array<vtkCellArray*, 4> Arrays;
  std::array<vtkIdType, 5> First{};

  explicit CellTable(vtkPolyData* data)
    : Arrays{ data->GetVerts(), data->GetLines(), data->GetPolys(), data->GetStrips() }
  {
    for (std::size_t t = 0; t < 4; ++t)
    {
      First[t + 1] = First[t] + (Arrays[t] ? Arrays[t]->GetNumberOfCells() : 0);
    }
  }
  vtkIdType Count() const { return First[4]; }
  std::size_t TypeOf(vtkIdType cell) const
  {
    std::size_t t = 0;
    while (cell >= First[t + 1])
    {
      ++t;
    }
    return t;
  }
  void Get(vtkIdType cell, vtkIdType& count, const vtkIdType*& points, vtkIdList* scratch) const
  {
    const std::size_t t = TypeOf(cell);
    Arrays[t]->GetCellAtId(cell - First[t], count, points, scratch);
  }
};

// What goes to each process: the points that stay in its slab, and the cells it gets.
struct Assignment
{
  std::vector<std::vector<vtkIdType>> PointsOf, CellsOf;
};

// The piece of `input` for process `part`: its points, then the other points of its cells, with
// their point data, cells and cell data; `numbers`, when given, become its global ids. `local`
// (every input point's row in the piece, -1 when not in it) is all -1 again on return.
vtkSmartPointer<vtkPolyData> MakePiece(vtkPolyData* input, const Assignment& assignment, int part,
  std::vector<vtkIdType>& local, vtkIdTypeArray* numbers)
{
  const std::vector<vtkIdType>& cells = assignment.CellsOf[static_cast<std::size_t>(part)];
  vtkNew<vtkIdList> taken; // (a list: the arrays copy such rows in bulk)
  for (vtkIdType i : assignment.PointsOf[static_cast<std::size_t>(part)])
  {
    local[static_cast<std::size_t>(i)] = taken->GetNumberOfIds();
    taken->InsertNextId(i);
  }
  const CellTable table(input);
  vtkNew<vtkIdList> scratch;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType c : cells)
  {
    table.Get(c, count, ids, scratch);
    for (vtkIdType j = 0; j < count; ++j)
    {
      if (local[static_cast<std::size_t>(ids[j])] < 0)
      {
        local[static_cast<std::size_t>(ids[j])] = taken->GetNumberOfIds();
        taken->InsertNextId(ids[j]);
      }
    }
  }

  auto piece = vtkSmartPointer<vtkPolyData>::New();
  const vtkIdType size = taken->GetNumberOfIds();
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  input->GetPoints()->GetPoints(taken, points);
  piece->SetPoints(points);
  vtkNew<vtkIdList> rows;
  rows->SetNumberOfIds(size);
  std::iota(rows->begin(), rows->end(), vtkIdType(0));
  vtkPointData* pd = piece->GetPointData();
  pd->CopyGlobalIdsOn(); // (off by default: a copy keeps the input's numbers here)
  pd->CopyAllocate(input->GetPointData(), size);
  pd->CopyData(input->GetPointData(), taken, rows);
  if (numbers)
  {
    vtkNew<vtkIdTypeArray> keys;
    keys->SetName(GlobalIdsName);
    keys->SetNumberOfValues(size);
    for (vtkIdType k = 0; k < size; ++k)
    {
      keys->SetValue(k, numbers->GetValue(taken->GetId(k)));
    }
    pd->RemoveArray(GlobalIdsName);
    pd->SetGlobalIds(keys);
  }

  std::array<vtkNew<vtkCellArray>, 4> arrays;
  vtkCellData* cd = piece->GetCellData();
  cd->CopyAllocate(input->GetCellData(), static_cast<vtkIdType>(cells.size()));
  std::vector<vtkIdType> renumbered;
  for (std::size_t k = 0; k < cells.size(); ++k)
  {
    table.Get(cells[k], count, ids, scratch);
    renumbered.resize(static_cast<std::size_t>(count));
    for (vtkIdType j = 0; j < count; ++j)
    {
      renumbered[static_cast<std::size_t>(j)] = local[static_cast<std::size_t>(ids[j])];
    }
    arrays[table.TypeOf(cells[k])]->InsertNextCell(count, renumbered.data());
    // cells arrive sorted by id, so by type: their rows follow VTK's order of the types
    cd->CopyData(input->GetCellData(), cells[k], static_cast<vtkIdType>(k));
  }
  piece->SetVerts(arrays[0]);
  piece->SetLines(arrays[1]);
  piece->SetPolys(arrays[2]);
  piece->SetStrips(arrays[3]);
  piece->GetFieldData()->ShallowCopy(input->GetFieldData());
  for (vtkIdType k = 0; k < taken->GetNumberOfIds(); ++k)
  {
    local[static_cast<std::size_t>(taken->GetId(k))] = -1;
  }
  return piece;
}

// `merged` with every point that repeats a global id replaced by its first occurrence.
void KeepOnePointPerNumber(vtkPolyData* merged, vtkPolyData* output)
{
  vtkDataArray* numbers = merged->GetPointData()->GetGlobalIds();
  const vtkIdType n = numbers ? merged->GetNumberOfPoints() : 0;
  std::unordered_map<std::int64_t, vtkIdType> first;
  std::vector<vtkIdType> to(static_cast<std::size_t>(n));
  pointdetail::IndexList kept;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const auto at = first.emplace(static_cast<std::int64_t>(numbers->GetTuple1(i)), i);
    to[static_cast<std::size_t>(i)] = at.first->second;
    if (at.second)
    {
      kept.push_back(i);
    }
  }
  if (!numbers || static_cast<vtkIdType>(kept.size()) == n)
  {
    output->ShallowCopy(merged);
    return;
  }
  for (vtkCellArray* cells :
    { merged->GetVerts(), merged->GetLines(), merged->GetPolys(), merged->GetStrips() })
  {
    vtkDataArray* connectivity = cells ? cells->GetConnectivityArray() : nullptr;
    for (vtkIdType j = 0; connectivity && j < connectivity->GetNumberOfTuples(); ++j)
    {
      connectivity->SetTuple1(
        j, static_cast<double>(to[static_cast<std::size_t>(connectivity->GetTuple1(j))]));
    }
  }
  output->GetPointData()->CopyGlobalIdsOn();
  vtkPointDetailData::ExtractPoints(merged, kept, output);
}

// The slab of each point of `input`: along the longest axis of the bounding box of every
// process's points, cut where the histogram of their coordinates, summed, splits them evenly.
std::vector<int> SlabsOfPoints(
  const vtkPointDetailParallel::ControllerGroup& group, vtkPolyData* input, vtkIdType n)
{
  const double huge = std::numeric_limits<double>::max();
  std::vector<double> box(6, huge);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double* p = input->GetPoint(i);
    for (std::size_t c = 0; c < 3; ++c)
    {
      box[c] = std::min(box[c], p[c]);
      box[3 + c] = std::min(box[3 + c], -p[c]);
    }
  }
  group.Minimum(box);
  std::size_t axis = 0;
  for (std::size_t c = 1; c < 3; ++c)
  {
    axis = -box[3 + c] - box[c] > -box[3 + axis] - box[axis] ? c : axis;
  }
  const double low = box[axis], high = -box[3 + axis];
  std::vector<double> histogram(static_cast<std::size_t>(std::max(1024, 256 * group.Size())), 0.0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    histogram[pointdetail::SlabPartition::Bin(
      input->GetPoint(i)[axis], low, high, histogram.size())] += 1.0;
  }
  group.Sum(histogram);
  const pointdetail::SlabPartition slabs(low, high, histogram, group.Size());
  std::vector<int> slab(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    slab[static_cast<std::size_t>(i)] = slabs.SlabOf(input->GetPoint(i)[axis]);
  }
  return slab;
}

// Each cell to the slab of its first point; a point stays in its own slab when no cell uses it
// or one there does, else it goes only where its cells go (a mesh with a point per face corner
// would otherwise hold it twice).
Assignment Assign(vtkPolyData* input, const std::vector<int>& slab, int parts)
{
  Assignment assignment{ std::vector<std::vector<vtkIdType>>(static_cast<std::size_t>(parts)),
    std::vector<std::vector<vtkIdType>>(static_cast<std::size_t>(parts)) };
  const std::size_t n = slab.size();
  if (n == 0)
  {
    return assignment;
  }
  std::vector<char> used(n, 0), stays(n, 0);
  const CellTable table(input);
  vtkNew<vtkIdList> scratch;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType c = 0; c < table.Count(); ++c)
  {
    table.Get(c, count, ids, scratch);
    if (count == 0)
    {
      continue;
    }
    const int part = slab[static_cast<std::size_t>(ids[0])];
    assignment.CellsOf[static_cast<std::size_t>(part)].push_back(c);
    for (vtkIdType j = 0; j < count; ++j)
    {
      const auto p = static_cast<std::size_t>(ids[j]);
      used[p] = 1;
      stays[p] = stays[p] || slab[p] == part;
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (stays[i] || !used[i])
    {
      assignment.PointsOf[static_cast<std::size_t>(slab[i])].push_back(static_cast<vtkIdType>(i));
    }
  }
  return assignment;
}

// Every process sends each other its piece for it in turn (in rank order, so that every blocking
// send meets its receive), empty pieces included: they carry the field data. Returns the pieces
// received here, by source.
std::vector<vtkSmartPointer<vtkPolyData>> Exchange(vtkMultiProcessController* controller,
  vtkPolyData* input, const Assignment& assignment, vtkIdTypeArray* numbers)
{
  const int parts = controller->GetNumberOfProcesses();
  const int rank = controller->GetLocalProcessId();
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  std::vector<vtkIdType> local(static_cast<std::size_t>(n), -1);
  std::vector<vtkSmartPointer<vtkPolyData>> received(static_cast<std::size_t>(parts));
  for (int source = 0; source < parts; ++source)
  {
    if (source != rank)
    {
      received[static_cast<std::size_t>(source)] = vtkSmartPointer<vtkPolyData>::New();
      controller->Receive(received[static_cast<std::size_t>(source)], source, PieceTag);
      continue;
    }
    for (int part = 0; part < parts; ++part)
    {
      vtkSmartPointer<vtkPolyData> piece = n == 0
        ? vtkSmartPointer<vtkPolyData>::New()
        : MakePiece(input, assignment, part, local, numbers);
      if (part == rank)
      {
        received[static_cast<std::size_t>(part)] = piece;
      }
      else
      {
        controller->Send(piece, part, PieceTag);
      }
    }
  }
  return received;
}

// The pieces received appended, each point once; the field data of the first process whose
// input had points (`counts`: each process's input size).
void Merge(const std::vector<vtkSmartPointer<vtkPolyData>>& received,
  const std::vector<std::int64_t>& counts, vtkPolyData* output)
{
  vtkNew<vtkAppendPolyData> append;
  vtkFieldData* fields = nullptr;
  for (std::size_t source = 0; source < received.size(); ++source)
  {
    if (!fields && counts[source] > 0)
    {
      fields = received[source]->GetFieldData();
    }
    if (received[source]->GetNumberOfPoints() > 0)
    {
      append->AddInputData(received[source]);
    }
  }
  const int sources = append->GetNumberOfInputConnections(0);
  if (sources > 0)
  {
    append->Update();
    if (sources > 1) // (one source's piece holds each of its points once)
    {
      KeepOnePointPerNumber(append->GetOutput(), output);
    }
    else
    {
      output->ShallowCopy(append->GetOutput());
    }
  }
  if (fields)
  {
    output->GetFieldData()->ShallowCopy(fields);
  }
}
} // namespace

int vtkPointSetRedistribution::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const vtkIdType n = input && input->GetPoints() ? input->GetNumberOfPoints() : 0;
  vtkMultiProcessController* controller = this->DistributedController();
  if (!controller)
  {
    if (n == 0)
    {
      vtkErrorMacro(<< "the input has no points");
      return 0;
    }
    output->ShallowCopy(input);
    return 1;
  }

  const vtkPointDetailParallel::ControllerGroup group(controller);
  const int parts = group.Size();
  const int rank = group.Rank();
  const std::vector<std::int64_t> counts = group.Gather(std::vector<std::int64_t>{ n });
  std::int64_t total = 0, offset = 0;
  for (int r = 0; r < parts; ++r)
  {
    offset += r < rank ? counts[static_cast<std::size_t>(r)] : 0;
    total += counts[static_cast<std::size_t>(r)];
  }
  if (total == 0)
  {
    vtkErrorMacro(<< "the input has no points");
    return 0;
  }
  std::string error;
  if (!vtkPointDetailParallel::PiecesHoldTheFile(group, input, static_cast<double>(total), error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  // the points' numbers: the global ids where every piece has them, else the pieces' order
  const bool useGlobal = vtkPointDetailParallel::AllAgree(
    controller, n == 0 || input->GetPointData()->GetGlobalIds() != nullptr);
  vtkNew<vtkIdTypeArray> order;
  vtkIdTypeArray* numbers = useGlobal ? nullptr : order.Get();
  order->SetNumberOfValues(useGlobal ? 0 : n);
  for (vtkIdType i = 0; numbers && i < n; ++i)
  {
    order->SetValue(i, offset + i);
  }

  std::vector<int> slab;
  // (no error is expected: parts >= 2 and the histogram is never empty)
  if (!vtkPointDetailData::CallCore(this, [&] { slab = SlabsOfPoints(group, input, n); }))
  {
    return 0;
  }
  const Assignment assignment = Assign(input, slab, parts);
  this->UpdateProgress(0.3);
  const std::vector<vtkSmartPointer<vtkPolyData>> received =
    Exchange(controller, input, assignment, numbers);
  this->UpdateProgress(0.7);
  Merge(received, counts, output);
  this->UpdateProgress(1.0);
  return 1;
}
