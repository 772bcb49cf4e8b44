// A drag step of PointDetail against CGAL's as-rigid-as-possible deformation on the same model:
// a bumpy square of n x n vertices (triangulated for CGAL), a handle at its middle dragged along
// the normal, the region of radius 0.25 around it deforming.
// - PointDetail: the base surface stretched at the handle (StretchAtHandle), the detail of the
//   points it moves mapped again (DetailMapping::Update);
// - CGAL: Surface_mesh_deformation with that region as its ROI and the vertices within 0.02 of the
//   handle as its control, 5 iterations a step (the factorization made once, before timing).
// Both report the time a step takes per point it moves ("time/moved point").
//   build/bin/PointDetailDeformationComparison
#include "DetailExtraction.h"
#include "DetailMapping.h"
#include "HandleStretch.h"
#include "MultilevelBSplineFit.h"
#include "SyntheticPatches.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

using namespace pointdetail;

namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

const double RegionRadius = 0.25;
const double ControlRadius = 0.02;
const Vector2 Handle(0.5, 0.5);

struct Model
{
  synthetic::GridPatch Grid;
  int N = 0;
  BSplineLattice Lattice;
  DetailExtractionResult Detail;
};

const Model& Get(std::int64_t points)
{
  static std::map<std::int64_t, std::unique_ptr<Model>> cache;
  auto& entry = cache[points];
  if (!entry)
  {
    entry = std::make_unique<Model>();
    entry->N = static_cast<int>(std::sqrt(static_cast<double>(points)));
    entry->Grid = synthetic::MakeBumpyGrid(entry->N,
      { { 0.3, 0.3, 0.1, 0.01 }, { 0.6, 0.55, 0.08, 0.01 }, { 0.45, 0.7, 0.05, -0.01 } }, 0.0);
    MultilevelFitOptions fit;
    fit.NumberOfLevels = 6;
    fit.InitialSpansU = fit.InitialSpansV = 1;
    entry->Lattice = FitMultilevelBSpline(entry->Grid.UV, entry->Grid.Points, {}, fit).Lattice;
    entry->Detail = ExtractDetail(entry->Lattice, entry->Grid.UV, entry->Grid.Points, {}, {});
  }
  return *entry;
}

void PerMovedPoint(benchmark::State& state, std::size_t moved)
{
  state.counters["moved points"] = static_cast<double>(moved);
  state.counters["ns/moved point"] = benchmark::Counter(static_cast<double>(moved) * 1e-9,
    benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void PointDetailDrag(benchmark::State& state)
{
  const Model& m = Get(state.range(0));
  DetailMapping mapping(m.Detail.UV, m.Detail.Detail, m.Detail.NormalCoefficients);
  Points3 points;
  mapping.Map(m.Lattice, 1.0, points, nullptr);
  StretchOptions options;
  options.Handle = Handle;
  options.Radius = RegionRadius;
  BSplineLattice current = m.Lattice;
  std::size_t moved = 0;
  int step = 0;
  for (auto _ : state)
  {
    const double dz = (++step % 20 < 10 ? 1.0 : -1.0) * 1e-3;
    const BSplineLattice edited = StretchAtHandle(current, options, Vector3(0, 0, dz));
    moved = mapping.Update(current, edited, 1.0, points, nullptr);
    current = edited;
  }
  PerMovedPoint(state, moved);
}

template <CGAL::Deformation_algorithm_tag Algorithm>
void CgalDrag(benchmark::State& state)
{
  const Model& m = Get(state.range(0));
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertices;
  for (const auto& p : m.Grid.Points)
  {
    vertices.push_back(mesh.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z())));
  }
  const int n = m.N;
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const auto a = vertices[i + j * n], b = vertices[i + 1 + j * n],
                 c = vertices[i + 1 + (j + 1) * n], d = vertices[i + (j + 1) * n];
      mesh.add_face(a, b, c);
      mesh.add_face(a, c, d);
    }
  }
  using Deformation = CGAL::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, Algorithm>;
  Deformation deformation(mesh);
  std::vector<Mesh::Vertex_index> control;
  std::size_t roi = 0;
  for (std::size_t k = 0; k < vertices.size(); ++k)
  {
    const double r = (m.Grid.UV[k] - Handle).norm();
    if (r < RegionRadius)
    {
      deformation.insert_roi_vertex(vertices[k]);
      ++roi;
      if (r < ControlRadius)
      {
        deformation.insert_control_vertex(vertices[k]);
        control.push_back(vertices[k]);
      }
    }
  }
  if (!deformation.preprocess())
  {
    state.SkipWithError("CGAL's deformation could not factor its system");
    return;
  }
  int step = 0;
  for (auto _ : state)
  {
    const double dz = (++step % 20 < 10 ? 1.0 : -1.0) * 1e-3;
    deformation.translate(control.begin(), control.end(), Kernel::Vector_3(0, 0, dz));
    deformation.deform(5, 0.0);
  }
  state.counters["control vertices"] = static_cast<double>(control.size());
  PerMovedPoint(state, roi);
}

void CgalSpokesAndRims(benchmark::State& state)
{
  CgalDrag<CGAL::SPOKES_AND_RIMS>(state);
}

void CgalOriginalArap(benchmark::State& state)
{
  CgalDrag<CGAL::ORIGINAL_ARAP>(state);
}

} // namespace

BENCHMARK(PointDetailDrag)->Arg(250000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(CgalSpokesAndRims)->Arg(250000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(CgalOriginalArap)->Arg(250000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
