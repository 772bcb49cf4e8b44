// The pipeline on a synthetic cloud split over MPI ranks, as pvbatch runs it: each rank makes
// only its own block of a bumpy height field of N points (5 million by default) and the
// filters run collectively: selection of a patch, parameterization of its simplified subset,
// base surface fit, extraction, mapping onto an edited lattice. Reported per stage (the
// slowest rank), and each rank's peak memory beside the share of the cloud it holds. And the
// redistribution of a cloud that the first rank holds whole (a reader's output) into slabs.
// Run: mpirun --allow-run-as-root --oversubscribe -np 4 build/bin/PointDetailDistributedBenchmarks
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMeshlessParameterization.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPointPatchSelection.h"
#include "vtkPointSetRedistribution.h"

#include <benchmark/benchmark.h>

#include <vtkCellArray.h>
#include <vtkCommunicator.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkMPIController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <string>

namespace
{
vtkMultiProcessController* Controller = nullptr;
double StartMegabytes = 0.0; // the process before any data: libraries, MPI

// this rank's rows of a side x side height field over the unit square, with global ids (all of
// them on the first rank when `wholeOnFirst`)
vtkSmartPointer<vtkPolyData> CloudBlock(std::int64_t points, bool wholeOnFirst = false)
{
  const auto side = static_cast<std::int64_t>(std::sqrt(static_cast<double>(points)));
  const int rank = Controller->GetLocalProcessId();
  const int ranks = wholeOnFirst ? 1 : Controller->GetNumberOfProcesses();
  const std::int64_t first = rank < ranks ? side * rank / ranks : 0;
  const std::int64_t last = rank < ranks ? side * (rank + 1) / ranks : 0;
  vtkNew<vtkPoints> coordinates;
  coordinates->SetDataTypeToDouble();
  coordinates->Allocate((last - first) * side);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalIds");
  for (std::int64_t j = first; j < last; ++j)
  {
    for (std::int64_t i = 0; i < side; ++i)
    {
      const double u = (i + 0.3 * std::sin(7.1 * (i + j * side))) / (side - 1);
      const double v = (j + 0.3 * std::cos(3.7 * (i + j * side))) / (side - 1);
      const double z = 0.05 * std::exp(-((u - 0.5) * (u - 0.5) + (v - 0.5) * (v - 0.5)) / 0.01) +
        0.002 * std::sin(60 * u) * std::sin(60 * v);
      coordinates->InsertNextPoint(u, v, z);
      ids->InsertNextValue(i + j * side);
    }
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(coordinates);
  cloud->GetPointData()->SetGlobalIds(ids);
  return cloud;
}

double PeakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

double Slowest(double seconds)
{
  double slowest = 0.0;
  Controller->AllReduce(&seconds, &slowest, 1, vtkCommunicator::MAX_OP);
  return slowest;
}

void Pipeline(benchmark::State& state)
{
  const std::int64_t points = state.range(0);
  const double patchRadius = 0.01 * static_cast<double>(state.range(1)); // of the unit square
  for (auto _ : state)
  {
    auto clock = std::chrono::steady_clock::now();
    auto lap = [&clock](const char* name, benchmark::State& s) {
      const auto now = std::chrono::steady_clock::now();
      s.counters[std::string(name) + " s"] =
        Slowest(std::chrono::duration<double>(now - clock).count());
      clock = now;
    };
    const auto cloud = CloudBlock(points);
    lap("make cloud", state);
    vtkNew<vtkPointPatchSelection> selection;
    selection->SetInputData(cloud);
    selection->SetSeedPoint(0.5, 0.5, 0.0);
    selection->SetRadius(patchRadius);
    selection->Update();
    lap("select", state);
    vtkNew<vtkMeshlessParameterization> parameterization;
    parameterization->SetInputConnection(selection->GetOutputPort());
    parameterization->SetSimplifiedPointCount(20000);
    parameterization->Update();
    lap("parameterize", state);
    if (vtkDataArray* folded =
          parameterization->GetOutput()->GetFieldData()->GetArray("FoldedFacesBefore"))
    {
      state.counters["folded before untangling"] = folded->GetTuple1(0);
    }
    vtkNew<vtkMultilevelBSplineSurface> fit;
    fit->SetInputConnection(parameterization->GetOutputPort());
    fit->SetNumberOfLevels(6);
    fit->Update();
    lap("fit", state);
    vtkNew<vtkGeometricDetailExtraction> extraction;
    extraction->SetInputConnection(parameterization->GetOutputPort());
    extraction->SetLatticeConnection(fit->GetOutputPort(0));
    extraction->Update();
    lap("extract", state);
    // an edit: the middle of the lattice lifted
    vtkNew<vtkPolyData> edited;
    edited->DeepCopy(fit->GetOutput(0));
    vtkPoints* control = edited->GetPoints();
    for (vtkIdType c = control->GetNumberOfPoints() / 3; c < 2 * control->GetNumberOfPoints() / 3;
         ++c)
    {
      double p[3];
      control->GetPoint(c, p);
      p[2] += 0.01;
      control->SetPoint(c, p);
    }
    vtkNew<vtkGeometricDetailMapping> mapping;
    mapping->SetInputConnection(extraction->GetOutputPort());
    mapping->SetLatticeData(edited);
    mapping->Update();
    lap("map", state);
    double patch = static_cast<double>(selection->GetOutput()->GetNumberOfPoints()), total = 0.0;
    Controller->AllReduce(&patch, &total, 1, vtkCommunicator::SUM_OP);
    state.counters["patch points"] = total;
    if (total == 0.0 ||
      mapping->GetOutput()->GetNumberOfPoints() != selection->GetOutput()->GetNumberOfPoints())
    {
      state.SkipWithError("the pipeline failed");
    }
    const double cloudMegabytes = static_cast<double>(cloud->GetActualMemorySize()) / 1024.0;
    double largestCloud = 0.0;
    Controller->AllReduce(&cloudMegabytes, &largestCloud, 1, vtkCommunicator::MAX_OP);
    state.counters["cloud MB per rank"] = largestCloud;
  }
  double peak = PeakMegabytes(), largest = 0.0;
  Controller->AllReduce(&peak, &largest, 1, vtkCommunicator::MAX_OP);
  state.counters["peak MB per rank"] = largest;
  double start = StartMegabytes, largestStart = 0.0;
  Controller->AllReduce(&start, &largestStart, 1, vtkCommunicator::MAX_OP);
  state.counters["start MB per rank"] = largestStart;
  state.counters["ranks"] = Controller->GetNumberOfProcesses();
}
void Redistribute(benchmark::State& state)
{
  const auto cloud = CloudBlock(state.range(0), true);
  vtkIdType smallest = 0, largest = 0;
  for (auto _ : state)
  {
    vtkNew<vtkPointSetRedistribution> redistribution;
    redistribution->SetInputData(cloud);
    redistribution->Update();
    const vtkIdType mine = redistribution->GetOutput()->GetNumberOfPoints();
    Controller->AllReduce(&mine, &smallest, 1, vtkCommunicator::MIN_OP);
    Controller->AllReduce(&mine, &largest, 1, vtkCommunicator::MAX_OP);
    if (smallest == 0 && Controller->GetNumberOfProcesses() > 1)
    {
      state.SkipWithError("a rank got no points");
    }
  }
  state.counters["smallest slab"] = static_cast<double>(smallest);
  state.counters["largest slab"] = static_cast<double>(largest);
  state.counters["ranks"] = Controller->GetNumberOfProcesses();
}
} // namespace

// fixed iterations: every rank must run the same collective steps
BENCHMARK(Pipeline)->Args({ 5000000, 10 })->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(Redistribute)->Arg(5000000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

int main(int argc, char** argv)
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  Controller = controller;
  StartMegabytes = PeakMegabytes();
  benchmark::Initialize(&argc, argv);
  std::ofstream nowhere;
  benchmark::ConsoleReporter quiet;
  quiet.SetOutputStream(&nowhere);
  quiet.SetErrorStream(&nowhere);
  if (controller->GetLocalProcessId() == 0)
  {
    benchmark::RunSpecifiedBenchmarks();
  }
  else
  {
    benchmark::RunSpecifiedBenchmarks(&quiet); // the same steps, reported by rank 0
  }
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return 0;
}
