#include "vtkPointDetailAlgorithm.h"

#include "vtkPointDetailData.h"
#include "vtkPointDetailParallel.h"

#include <vtkCommunicator.h>
#include <vtkDataObject.h>
#include <vtkIdTypeArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

namespace
{
constexpr const char* OwnerName = "vtkPointDetailOwner";
}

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

int vtkPointDetailAlgorithm::RequestWhole(vtkInformation* request, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, const std::vector<int>& gathered, const std::vector<int>& shared,
  const std::vector<int>& outputs)
{
  vtkMultiProcessController* controller = this->DistributedController();
  const int rank = controller->GetLocalProcessId();
  const int ports = this->GetNumberOfInputPorts();
  std::vector<vtkSmartPointer<vtkInformationVector>> wholeInputs(static_cast<std::size_t>(ports));
  std::vector<vtkInformationVector*> raw(static_cast<std::size_t>(ports));
  std::vector<vtkIdType> firstRow(static_cast<std::size_t>(ports), 0); // this process's rows
  std::vector<vtkIdType> ownRows(static_cast<std::size_t>(ports), 0);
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
        // every point tagged with its process, so that each takes its own back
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
        const vtkIdType mine = tagged->GetNumberOfPoints();
        std::vector<vtkIdType> counts(static_cast<std::size_t>(controller->GetNumberOfProcesses()));
        controller->AllGather(&mine, counts.data(), 1);
        if (c == 0) // the rows of a port's first connection (the filters have one each)
        {
          for (int r = 0; r < rank; ++r)
          {
            firstRow[static_cast<std::size_t>(p)] += counts[static_cast<std::size_t>(r)];
          }
          ownRows[static_cast<std::size_t>(p)] = mine;
        }
        whole = vtkPointDetailParallel::Gathered(controller, tagged);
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
  this->Whole = true;
  const int ok = this->RequestData(request, raw.data(), wholeOutputs);
  this->Whole = false;
  this->WholeFirstRow = firstRow;
  for (int o = 0; ok && o < this->GetNumberOfOutputPorts(); ++o)
  {
    vtkPolyData* whole = vtkPolyData::GetData(wholeOutputs, o);
    vtkPolyData* output = vtkPolyData::GetData(outputVector, o);
    const int rows = o < static_cast<int>(outputs.size()) ? outputs[static_cast<std::size_t>(o)] : EveryProcess;
    if (rows == EveryProcess)
    {
      output->ShallowCopy(whole);
    }
    else
    {
      pointdetail::IndexList mine;
      vtkDataArray* owner = whole->GetPointData()->GetArray(OwnerName);
      for (vtkIdType i = 0; i < whole->GetNumberOfPoints(); ++i)
      {
        const bool own = rows == ByOwner
          ? owner && std::lround(owner->GetTuple1(i)) == rank
          : i >= firstRow[static_cast<std::size_t>(rows)] &&
            i < firstRow[static_cast<std::size_t>(rows)] + ownRows[static_cast<std::size_t>(rows)];
        if (own)
        {
          mine.push_back(i);
        }
      }
      vtkPointDetailData::ExtractPoints(whole, mine, output);
      output->GetFieldData()->ShallowCopy(whole->GetFieldData());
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
