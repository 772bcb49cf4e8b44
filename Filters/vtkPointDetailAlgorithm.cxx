#include "vtkPointDetailAlgorithm.h"

#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommunicator.h>
#include <vtkDataObject.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace
{
constexpr const char* OwnerName = "vtkPointDetailOwner";
}

vtkCxxSetObjectMacro(vtkPointDetailAlgorithm, Controller, vtkMultiProcessController);

vtkPointDetailAlgorithm::vtkPointDetailAlgorithm()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

namespace
{
// The row of the gathered `whole` each point of the piece `points` is: where the piece has
// copies of other processes' points, found by number (OriginalIds, or global ids), a copy being
// its owner's row; else its `count` rows follow one another from `first`. -1: not found.
pointdetail::IndexList RowsOfPoints(
  vtkPolyData* points, vtkPolyData* whole, vtkIdType first, vtkIdType count)
{
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  pointdetail::IndexList rows(static_cast<std::size_t>(n), -1);
  const std::vector<char> copied = vtkPointDetailParallel::CopiedPoints(points);
  auto numbersOf = [](vtkPolyData* data) {
    vtkDataArray* numbers = data->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName());
    return numbers ? numbers : data->GetPointData()->GetGlobalIds();
  };
  vtkDataArray* local = n > 0 ? numbersOf(points) : nullptr;
  vtkDataArray* numbers = whole && local ? numbersOf(whole) : nullptr;
  if (std::find(copied.begin(), copied.end(), 1) == copied.end() || !numbers)
  {
    for (vtkIdType i = 0; i < n && i < count; ++i)
    {
      rows[static_cast<std::size_t>(i)] = first + i;
    }
    return rows;
  }
  // this process's own rows first, so that a number it holds twice finds its own
  std::unordered_map<std::int64_t, vtkIdType> byNumber;
  for (vtkIdType i = first; i < first + count; ++i)
  {
    byNumber.emplace(static_cast<std::int64_t>(numbers->GetTuple1(i)), i);
  }
  for (vtkIdType i = 0; i < numbers->GetNumberOfTuples(); ++i)
  {
    byNumber.emplace(static_cast<std::int64_t>(numbers->GetTuple1(i)), i);
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const auto at = byNumber.find(static_cast<std::int64_t>(local->GetTuple1(i)));
    rows[static_cast<std::size_t>(i)] = at != byNumber.end() ? at->second : -1;
  }
  return rows;
}

// This process's part of `whole`: the points it owns (by the owner tag), and the cells whose
// first point it owns, whole, with copies of their other points, marked DUPLICATEPOINT (each
// cell on one process, as the selection splits a mesh)
void SharedOutByOwner(
  vtkMultiProcessController* controller, vtkPolyData* whole, vtkPolyData* output)
{
  const int rank = controller->GetLocalProcessId();
  vtkDataArray* owner = whole->GetPointData()->GetArray(OwnerName);
  const vtkIdType n = whole->GetNumberOfPoints();
  std::vector<char> own(static_cast<std::size_t>(n), 0), taken(static_cast<std::size_t>(n), 0);
  for (vtkIdType i = 0; owner && i < n; ++i)
  {
    own[static_cast<std::size_t>(i)] = taken[static_cast<std::size_t>(i)] =
      std::lround(owner->GetTuple1(i)) == rank;
  }
  vtkIdType count = 0;
  const vtkIdType* cell = nullptr;
  bool copies = false;
  for (vtkCellArray* cells : { whole->GetLines(), whole->GetPolys(), whole->GetStrips() })
  {
    for (cells->InitTraversal(); cells->GetNextCell(count, cell);)
    {
      if (count > 0 && own[static_cast<std::size_t>(cell[0])])
      {
        for (vtkIdType j = 0; j < count; ++j)
        {
          copies = copies || !taken[static_cast<std::size_t>(cell[j])];
          taken[static_cast<std::size_t>(cell[j])] = 1;
        }
      }
    }
  }
  pointdetail::IndexList mine;
  std::vector<char> copied;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (taken[static_cast<std::size_t>(i)])
    {
      mine.push_back(i);
      copied.push_back(own[static_cast<std::size_t>(i)] ? 0 : 1);
    }
  }
  // ExtractPoints keeps the cells among the points taken; those of another process go
  vtkPointDetailData::ExtractPoints(whole, mine, output);
  if (copies)
  {
    vtkCellArray* kept[4] = { output->GetVerts(), output->GetLines(), output->GetPolys(),
      output->GetStrips() };
    for (vtkCellArray* cells : kept)
    {
      vtkNew<vtkCellArray> firstOwned;
      for (cells->InitTraversal(); cells->GetNextCell(count, cell);)
      {
        if (count > 0 && !copied[static_cast<std::size_t>(cell[0])])
        {
          firstOwned->InsertNextCell(count, cell);
        }
      }
      cells->DeepCopy(firstOwned);
    }
    output->GetCellData()->Initialize(); // (the cells were dropped and kept by kind)
  }
  // the ghost array on every piece when one has copies (appended pieces keep only the arrays
  // they all have)
  if (!vtkPointDetailParallel::AllAgree(controller, !copies))
  {
    vtkPointDetailParallel::MarkCopiedPoints(output, copied);
  }
  output->GetFieldData()->ShallowCopy(whole->GetFieldData());
}

// Where this process's points are in the whole gathered from every process: its first row
// there, its number of rows, and the whole row of each of its points (RowsOfPoints).
struct PieceRows
{
  vtkIdType First = 0;
  vtkIdType Own = 0;
  pointdetail::IndexList Rows;
};

// `points` gathered from every process, each point tagged with its process so that each takes
// its own back (a copy of another process's point is not gathered: its owner's stands for it);
// with `rows`, where this process's points are in it.
vtkSmartPointer<vtkDataObject> GatheredWithRows(
  vtkMultiProcessController* controller, vtkPolyData* points, PieceRows* rows)
{
  const int rank = controller->GetLocalProcessId();
  auto tagged = vtkSmartPointer<vtkPolyData>::New();
  if (points)
  {
    tagged->ShallowCopy(points);
  }
  // (ids, which VTK does not interpolate: a new point takes its heaviest source's)
  vtkNew<vtkIdTypeArray> owner;
  owner->SetName(OwnerName);
  owner->SetNumberOfTuples(tagged->GetNumberOfPoints());
  owner->Fill(rank);
  tagged->GetPointData()->AddArray(owner);
  const vtkSmartPointer<vtkPolyData> whole = vtkPointDetailParallel::Gathered(controller, tagged);
  if (!rows)
  {
    return whole;
  }
  // the pieces follow one another in rank order: this process's rows are those tagged with it
  vtkDataArray* tags = whole->GetPointData()->GetArray(OwnerName);
  for (vtkIdType i = 0; tags && i < tags->GetNumberOfTuples(); ++i)
  {
    const long from = std::lround(tags->GetTuple1(i));
    rows->First += from < rank;
    rows->Own += from == rank;
  }
  rows->Rows = RowsOfPoints(points, whole, rows->First, rows->Own);
  return whole;
}

// The rows `rows` of `whole` (this process's points of an input, its copies of others' too)
// into `output`, with the cells of the kinds the filter keeps as the input's piece `shape` has
// them (each cell on one process): the piece keeps its shape.
void SharedOutAsInput(
  vtkPolyData* whole, const pointdetail::IndexList& rows, vtkPolyData* shape, vtkPolyData* output)
{
  vtkPointDetailData::ExtractPoints(whole, rows, output);
  // the kinds of cells the filter keeps, as the piece has them (each cell on one process)
  if (shape && shape->GetNumberOfCells() > 0)
  {
    vtkCellArray* kept[4] = { whole->GetVerts(), whole->GetLines(), whole->GetPolys(),
      whole->GetStrips() };
    vtkCellArray* piece[4] = { shape->GetVerts(), shape->GetLines(), shape->GetPolys(),
      shape->GetStrips() };
    vtkSmartPointer<vtkCellArray> cells[4] = { output->GetVerts(), output->GetLines(),
      output->GetPolys(), output->GetStrips() };
    bool fromPiece = true; // every kind of cell as the piece has it: its cell data too
    for (int type = 0; type < 4; ++type)
    {
      if (kept[type]->GetNumberOfCells() == 0)
      {
        fromPiece = fromPiece && piece[type]->GetNumberOfCells() == 0;
        cells[type] = vtkSmartPointer<vtkCellArray>::New();
      }
      else if (piece[type]->GetNumberOfCells() > 0)
      {
        cells[type] = piece[type];
      }
      else
      {
        fromPiece = false; // (cells the filter made, among this process's points)
      }
    }
    output->SetVerts(cells[0]);
    output->SetLines(cells[1]);
    output->SetPolys(cells[2]);
    output->SetStrips(cells[3]);
    if (fromPiece)
    {
      output->GetCellData()->ShallowCopy(shape->GetCellData());
    }
    else
    {
      output->GetCellData()->Initialize();
    }
  }
  output->GetFieldData()->ShallowCopy(whole->GetFieldData());
}
} // namespace

vtkPointDetailAlgorithm::~vtkPointDetailAlgorithm()
{
  this->SetController(nullptr);
}

vtkMultiProcessController* vtkPointDetailAlgorithm::DistributedController() const
{
  return vtkPointDetailParallel::IsDistributed(this->Controller) ? this->Controller : nullptr;
}

vtkTypeBool vtkPointDetailAlgorithm::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    // a parallel reader's piece that could not be read (vtkPointDetailXMLPPolyDataReader):
    // refused on every process together, before any of them waits in a collective step
    bool unread = false;
    for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
    {
      for (int c = 0; c < inputVector[port]->GetNumberOfInformationObjects(); ++c)
      {
        vtkDataObject* input = vtkDataObject::GetData(inputVector[port], c);
        unread = unread ||
          (input && input->GetFieldData() &&
            input->GetFieldData()->GetArray(vtkPointDetailArrays::PieceNotReadName()));
      }
    }
    if (!vtkPointDetailParallel::AllAgree(this->DistributedController(), !unread))
    {
      vtkErrorMacro(<< (unread ? "this process could not read its piece of the input"
                               : "another process could not read its piece of the input"));
      return 0;
    }
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkPointDetailAlgorithm::RequestWhole(vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  const std::vector<int>& gathered, const std::vector<int>& shared, const std::vector<int>& outputs)
{
  vtkMultiProcessController* controller = this->DistributedController();
  const int ports = this->GetNumberOfInputPorts();
  std::vector<vtkSmartPointer<vtkInformationVector>> wholeInputs(static_cast<std::size_t>(ports));
  std::vector<vtkInformationVector*> raw(static_cast<std::size_t>(ports));
  std::vector<PieceRows> pieceRows(static_cast<std::size_t>(ports)); // this process's points
  for (int p = 0; p < ports; ++p)
  {
    auto& vector = wholeInputs[static_cast<std::size_t>(p)];
    vector = vtkSmartPointer<vtkInformationVector>::New();
    const bool gather = std::find(gathered.begin(), gathered.end(), p) != gathered.end();
    const bool share = std::find(shared.begin(), shared.end(), p) != shared.end();
    for (int c = 0; c < inputVector[p]->GetNumberOfInformationObjects(); ++c)
    {
      vtkDataObject* local = vtkDataObject::GetData(inputVector[p], c);
      vtkSmartPointer<vtkDataObject> whole = local;
      auto* points = vtkPolyData::SafeDownCast(local);
      if (gather)
      {
        // (the rows of a port's first connection only: the filters have one each)
        whole = GatheredWithRows(
          controller, points, c == 0 ? &pieceRows[static_cast<std::size_t>(p)] : nullptr);
      }
      else if (share && (points || !local))
      {
        whole = vtkPointDetailParallel::Shared(controller, points);
      }
      auto info = vtkSmartPointer<vtkInformation>::New();
      info->Set(vtkDataObject::DATA_OBJECT(), whole);
      vector->Append(info);
    }
    raw[static_cast<std::size_t>(p)] = vector;
  }
  // the outputs computed whole, then shared out
  vtkNew<vtkInformationVector> wholeOutputs;
  for (int o = 0; o < this->GetNumberOfOutputPorts(); ++o)
  {
    auto info = vtkSmartPointer<vtkInformation>::New();
    info->Set(vtkDataObject::DATA_OBJECT(), vtkSmartPointer<vtkPolyData>::New());
    wholeOutputs->Append(info);
  }
  // every process's points found in the whole (a copy whose owner no process has is not)
  bool found = true;
  for (const auto& rows : pieceRows)
  {
    found = found && std::find(rows.Rows.begin(), rows.Rows.end(), -1) == rows.Rows.end();
  }
  if (!vtkPointDetailParallel::AllAgree(controller, found))
  {
    vtkErrorMacro(<< "a point marked as a copy (vtkGhostType) has no owner on any process");
    return 0;
  }
  this->Whole = true;
  const int ok = this->RequestData(request, raw.data(), wholeOutputs);
  this->Whole = false;
  this->WholeFirstRow.clear();
  this->WholeRows.clear();
  for (const PieceRows& rows : pieceRows)
  {
    this->WholeFirstRow.push_back(rows.First);
    this->WholeRows.push_back(rows.Rows);
  }
  for (int o = 0; ok && o < this->GetNumberOfOutputPorts(); ++o)
  {
    vtkPolyData* whole = vtkPolyData::GetData(wholeOutputs, o);
    vtkPolyData* output = vtkPolyData::GetData(outputVector, o);
    const int rows =
      o < static_cast<int>(outputs.size()) ? outputs[static_cast<std::size_t>(o)] : EveryProcess;
    if (rows == EveryProcess)
    {
      output->ShallowCopy(whole);
    }
    else if (rows == ByOwner)
    {
      SharedOutByOwner(controller, whole, output);
    }
    else
    {
      SharedOutAsInput(whole, pieceRows[static_cast<std::size_t>(rows)].Rows,
        vtkPolyData::GetData(inputVector[rows], 0), output);
    }
    output->GetPointData()->RemoveArray(OwnerName);
  }
  return ok;
}

void vtkPointDetailAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Controller: " << this->Controller << "\n";
}
