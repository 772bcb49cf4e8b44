// The detail mapping through its VTK filter against the core alone and against the bytes it
// must move: a bumpy plane of 1M points (UV, Detail and DetailNormal doubles in, points and
// float normals out) remapped onto an edited base surface.
//   build/bin/PointDetailFilterBenchmarks
#include "DetailExtraction.h"
#include "DetailMapping.h"
#include "MultilevelBSplineFit.h"
#include "SyntheticPatches.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkPointDetailData.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <map>
#include <memory>

using namespace pointdetail;

namespace
{

struct Fixture
{
  BSplineLattice Lattice;
  DetailExtractionResult Detail;
  vtkSmartPointer<vtkPolyData> Patch; // with UV, Detail and DetailNormal, as extraction leaves it
};

const Fixture& Get(std::int64_t points)
{
  static std::map<std::int64_t, std::unique_ptr<Fixture>> cache;
  auto& entry = cache[points];
  if (!entry)
  {
    entry = std::make_unique<Fixture>();
    const int n = static_cast<int>(std::sqrt(static_cast<double>(points)));
    const auto grid = synthetic::MakeBumpyGrid(
      n, { { 0.3, 0.3, 0.2, 0.02 }, { 0.7, 0.6, 0.25, -0.03 }, { 0.5, 0.5, 0.05, 0.005 } });
    MultilevelFitOptions fit;
    fit.NumberOfLevels = 7;
    fit.InitialSpansU = fit.InitialSpansV = 1;
    entry->Lattice = FitMultilevelBSpline(grid.UV, grid.Points, {}, fit).Lattice;
    entry->Detail = ExtractDetail(entry->Lattice, grid.UV, grid.Points, grid.Normals, {});
    entry->Patch = vtkSmartPointer<vtkPolyData>::New();
    entry->Patch->SetPoints(vtkPointDetailData::MakePoints(grid.Points));
    vtkPointData* pd = entry->Patch->GetPointData();
    pd->AddArray(vtkPointDetailData::MakeArray(vtkPointDetailArrays::UVName(), entry->Detail.UV));
    pd->AddArray(
      vtkPointDetailData::MakeArray(vtkPointDetailArrays::DetailName(), entry->Detail.Detail));
    pd->AddArray(vtkPointDetailData::MakeArray(
      vtkPointDetailArrays::DetailNormalName(), entry->Detail.NormalCoefficients));
  }
  return *entry;
}

// the lattice with every control point lifted by `lift`: every point moves
vtkSmartPointer<vtkPolyData> Lifted(const BSplineLattice& lattice, double lift)
{
  BSplineLattice edited = lattice;
  for (auto& c : edited.Points())
  {
    c.z() += lift;
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkPointDetailData::WriteLattice(edited, data);
  return data;
}

void Counters(benchmark::State& state, std::size_t points)
{
  state.counters["points"] = static_cast<double>(points);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points));
}

// The bytes a remap must read and write at the least: UV, Detail and DetailNormal in (64 B a
// point), points and float normals out (36 B), in one pass.
void CopyTheBytes(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  vtkPointData* pd = f.Patch->GetPointData();
  const auto n = static_cast<std::size_t>(f.Patch->GetNumberOfPoints());
  const auto* uv = vtkDoubleArray::SafeDownCast(pd->GetArray("UV"))->GetPointer(0);
  const auto* detail = vtkDoubleArray::SafeDownCast(pd->GetArray("Detail"))->GetPointer(0);
  const auto* normal = vtkDoubleArray::SafeDownCast(pd->GetArray("DetailNormal"))->GetPointer(0);
  for (auto _ : state)
  {
    vtkNew<vtkDoubleArray> points;
    points->SetNumberOfComponents(3);
    points->SetNumberOfTuples(static_cast<vtkIdType>(n));
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(static_cast<vtkIdType>(n));
    double* p = points->GetPointer(0);
    float* m = normals->GetPointer(0);
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        p[3 * i + c] = detail[3 * i + c] + uv[2 * i + (c & 1)];
        m[3 * i + c] = static_cast<float>(normal[3 * i + c]);
      }
    }
    benchmark::DoNotOptimize(p);
    benchmark::DoNotOptimize(m);
  }
  Counters(state, n);
}

// the core alone, into its own arrays
void RemapCore(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  const DetailMapping mapping(f.Detail.UV, f.Detail.Detail, f.Detail.NormalCoefficients);
  Points3 points, normals;
  for (auto _ : state)
  {
    mapping.Map(f.Lattice, 1.0, points, &normals);
    benchmark::DoNotOptimize(points.data());
  }
  Counters(state, points.size());
}

// vtkGeometricDetailMapping onto a base whose every control point moved, each update a new base:
// a full remap. Arg 1: whether each update is also a new filter (which reads its input anew).
void RemapThroughFilter(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  const bool fresh = state.range(1) != 0;
  const vtkSmartPointer<vtkPolyData> bases[2] = { Lifted(f.Lattice, 0.01),
    Lifted(f.Lattice, 0.02) };
  auto mapping = vtkSmartPointer<vtkGeometricDetailMapping>::New();
  mapping->SetInputData(f.Patch);
  mapping->SetLatticeData(bases[1]);
  mapping->Update();
  int which = 0;
  for (auto _ : state)
  {
    if (fresh)
    {
      state.PauseTiming();
      mapping = vtkSmartPointer<vtkGeometricDetailMapping>::New();
      mapping->SetInputData(f.Patch);
      state.ResumeTiming();
    }
    mapping->SetLatticeData(bases[which]);
    which = 1 - which;
    mapping->Update();
    benchmark::DoNotOptimize(mapping->GetOutput()->GetPoints());
  }
  Counters(state, static_cast<std::size_t>(f.Patch->GetNumberOfPoints()));
}

} // namespace

BENCHMARK(CopyTheBytes)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(RemapCore)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(RemapThroughFilter)
  ->Args({ 1000000, 0 })
  ->Args({ 1000000, 1 })
  ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
