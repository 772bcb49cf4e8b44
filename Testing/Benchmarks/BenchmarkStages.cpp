// The stages of the detail pipeline on synthetic disk patches of 100k and 1M points (a bumpy
// plane lifted onto a sphere cap), as the speed targets state them.
#include "DetailExtraction.h"
#include "DetailMapping.h"
#include "DetailResampling.h"
#include "DetailTransfer.h"
#include "DirectFFD.h"
#include "GeodesicPatchSelection.h"
#include "HandleStretch.h"
#include "HandleTwist.h"
#include "KdTree.h"
#include "MeshlessParameterization.h"
#include "MultilevelBSplineFit.h"
#include "PatchPaste.h"
#include "StrokeSculpt.h"
#include "SyntheticPatches.h"

#include <benchmark/benchmark.h>

#include <chrono>

#include <cmath>
#include <map>
#include <memory>

using namespace pointdetail;

namespace
{

// Everything a stage needs, computed once per size.
struct Fixture
{
  synthetic::DiskPatch Patch;
  MeshlessParameterizationResult Parameters;
  MultilevelFitResult Fit;
  DetailExtractionResult Detail;
  IndexList Subset;
};

const Fixture& Get(std::int64_t points)
{
  static std::map<std::int64_t, std::unique_ptr<Fixture>> cache;
  auto& entry = cache[points];
  if (!entry)
  {
    entry = std::make_unique<Fixture>();
    // a grid of n x n keeps pi/4 of its points inside the disk
    const int n = static_cast<int>(std::sqrt(points / (M_PI / 4.0)));
    const int rim = static_cast<int>(M_PI * n);
    const auto lift = [](double x, double y) {
      auto [p, normal] = synthetic::SphereCap(1.5)(x, y);
      const double bump = 0.003 * std::sin(40 * x) * std::sin(40 * y);
      return std::make_pair(Vector3(p + bump * normal), normal);
    };
    entry->Patch = synthetic::MakeDisk(n, rim, lift);
    MeshlessParameterizationOptions options;
    options.SimplifiedPointCount = 10000;
    entry->Parameters = ParameterizeMeshless(
      entry->Patch.Points, entry->Patch.Normals, entry->Patch.Boundary, options);
    for (std::size_t i = 0; i < entry->Parameters.Simplified.size(); ++i)
    {
      if (entry->Parameters.Simplified[i])
      {
        entry->Subset.push_back(static_cast<Index>(i));
      }
    }
    MultilevelFitOptions fit;
    fit.NumberOfLevels = 8;
    fit.InitialSpansU = fit.InitialSpansV = 1;
    entry->Fit = FitMultilevelBSpline(entry->Parameters.UV, entry->Patch.Points, {}, fit);
    entry->Detail =
      ExtractDetail(entry->Fit.Lattice, entry->Parameters.UV, entry->Patch.Points, {}, {});
  }
  return *entry;
}

void Counters(benchmark::State& state, std::size_t points)
{
  state.counters["points"] = static_cast<double>(points);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points));
}

// The geodesic disk of 0.4 round the middle of the patch's points (a cloud: no faces), with the
// loop of the reconstructed rim (second argument 1) or the polar loop (0).
void SelectPatch(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  PatchSelectionOptions options;
  const auto middle = synthetic::SphereCap(1.5)(0.5, 0.5);
  options.SeedPoint = middle.first;
  options.Radius = 0.4;
  options.ReconstructBoundary = state.range(1) != 0;
  PatchSelection patch;
  for (auto _ : state)
  {
    patch = SelectGeodesicPatch(f.Patch.Points, f.Patch.Normals, options);
  }
  Counters(state, f.Patch.Points.size());
  state.counters["patch points"] = static_cast<double>(patch.PatchIds.size());
  state.counters["loop points"] = static_cast<double>(patch.BoundaryLoop.size());
  state.counters["reconstructed"] = patch.BoundaryReconstructed ? 1.0 : 0.0;
}

// The k-d tree every stage searches: built over the disk's points, and the 11 nearest of
// every tenth of them (the selection's neighbour lists, in the points' order).
void KdTreeBuild(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  for (auto _ : state)
  {
    KdTree3 tree(f.Patch.Points);
    benchmark::DoNotOptimize(tree.Size());
  }
  Counters(state, f.Patch.Points.size());
}

void KdTreeNearest(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  const KdTree3 tree(f.Patch.Points);
  std::vector<KdTree3::Neighbor> found;
  for (auto _ : state)
  {
    for (std::size_t i = 0; i < f.Patch.Points.size(); i += 10)
    {
      tree.KNearest(f.Patch.Points[i], 11, found);
      benchmark::DoNotOptimize(found.data());
    }
  }
  Counters(state, f.Patch.Points.size() / 10);
}

// A disk of radius (second argument) hundredths round the middle, following the surface
// reconstructed through the points (third argument 1) or by its rim (0): the reconstruction's
// cost over the ball's points, up to MaximumReconstructedPoints.
void SelectReconstructedPatch(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  PatchSelectionOptions options;
  options.SeedPoint = synthetic::SphereCap(1.5)(0.5, 0.5).first;
  options.Radius = 0.01 * static_cast<double>(state.range(1));
  options.ReconstructSurface = state.range(2) != 0;
  PatchSelection patch;
  for (auto _ : state)
  {
    patch = SelectGeodesicPatch(f.Patch.Points, f.Patch.Normals, options);
  }
  Counters(state, f.Patch.Points.size());
  state.counters["patch points"] = static_cast<double>(patch.PatchIds.size());
  state.counters["surface reconstructed"] = patch.SurfaceReconstructed ? 1.0 : 0.0;
}

void ParameterizeHybrid(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  MeshlessParameterizationOptions options;
  options.SimplifiedPointCount = 10000;
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(
      ParameterizeMeshless(f.Patch.Points, f.Patch.Normals, f.Patch.Boundary, options));
  }
  Counters(state, f.Patch.Points.size());
}

void ParameterizeEveryPoint(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  MeshlessParameterizationOptions options;
  options.SimplifiedPointCount = 0;
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(
      ParameterizeMeshless(f.Patch.Points, f.Patch.Normals, f.Patch.Boundary, options));
  }
  Counters(state, f.Patch.Points.size());
}

// the default: the solved subset chosen from the patch's size
void ParameterizeDefault(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(
      ParameterizeMeshless(f.Patch.Points, f.Patch.Normals, f.Patch.Boundary, {}));
  }
  Counters(state, f.Patch.Points.size());
  state.counters["solved"] =
    static_cast<double>(AutomaticSimplifiedPointCount(static_cast<Index>(f.Patch.Points.size())));
}

void FitEightLevels(benchmark::State& state, bool subset)
{
  const Fixture& f = Get(state.range(0));
  MultilevelFitOptions options;
  options.NumberOfLevels = 8;
  options.InitialSpansU = options.InitialSpansV = 1;
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(FitMultilevelBSpline(
      f.Parameters.UV, f.Patch.Points, subset ? f.Subset : IndexList{}, options));
  }
  Counters(state, subset ? f.Subset.size() : f.Patch.Points.size());
}

void FitAllPoints(benchmark::State& state)
{
  FitEightLevels(state, false);
}

void FitSimplifiedSubset(benchmark::State& state)
{
  FitEightLevels(state, true);
}

// Six levels from 2 x 2 spans (the filter's default lattice) at every point, each level the
// least-squares fit (range 1: 0) or the paper's approximation (1), as issue measurements are made
void FitSixLevels(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  MultilevelFitOptions options;
  options.NumberOfLevels = 6;
  options.Method = state.range(1) == 0 ? LevelFit::LeastSquares : LevelFit::Approximation;
  double rms = 0.0;
  for (auto _ : state)
  {
    const auto fit = FitMultilevelBSpline(f.Parameters.UV, f.Patch.Points, {}, options);
    rms = fit.LevelResiduals.back();
    benchmark::DoNotOptimize(fit);
  }
  Counters(state, f.Patch.Points.size());
  state.counters["rms"] = rms;
}

void Extract(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(ExtractDetail(f.Fit.Lattice, f.Parameters.UV, f.Patch.Points, {}, {}));
  }
  Counters(state, f.Patch.Points.size());
}

void MapAll(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  const DetailMapping mapping(f.Detail.UV, f.Detail.Detail, f.Detail.NormalCoefficients);
  Points3 points, normals;
  for (auto _ : state)
  {
    mapping.Map(f.Fit.Lattice, 1.0, points, &normals);
    benchmark::DoNotOptimize(points.data());
  }
  Counters(state, f.Patch.Points.size());
}

// An interactive editing loop: each iteration edits the lattice and remaps only the points the
// edit moved. `edit` returns the edited copy of the current lattice.
template <typename Edit>
void EditAndMap(benchmark::State& state, Edit edit)
{
  const Fixture& f = Get(state.range(0));
  DetailMapping mapping(f.Detail.UV, f.Detail.Detail, f.Detail.NormalCoefficients);
  Points3 points, normals;
  mapping.Map(f.Fit.Lattice, 1.0, points, &normals);
  BSplineLattice current = f.Fit.Lattice;
  std::size_t updated = 0;
  for (auto _ : state)
  {
    const BSplineLattice edited = edit(current);
    updated = mapping.Update(current, edited, 1.0, points, &normals);
    current = edited;
  }
  state.counters["updated points"] = static_cast<double>(updated);
  Counters(state, updated);
}

// four neighbouring control points of the finest lattice move
void MapAfterLocalEdit(benchmark::State& state)
{
  EditAndMap(state, [](const BSplineLattice& current) {
    BSplineLattice edited = current;
    const int c = edited.SizeU() / 2;
    for (int dj = 0; dj < 2; ++dj)
    {
      for (int di = 0; di < 2; ++di)
      {
        edited(c + di, c + dj).z() += 1e-3;
      }
    }
    return edited;
  });
}

// direct FFD: three surface points dragged along their normals
void DirectFFDAndMap(benchmark::State& state)
{
  EditAndMap(state, [](const BSplineLattice& current) {
    std::vector<SurfaceConstraint> constraints;
    for (const Vector2 uv : { Vector2(0.5, 0.5), Vector2(0.52, 0.5), Vector2(0.5, 0.53) })
    {
      const SurfaceSample s = current.Sample(uv.x(), uv.y());
      constraints.push_back({ uv, s.Position + 1e-3 * s.Normal() });
    }
    return ApplyDirectFFD(current, constraints);
  });
}

// a sculpting stroke across the middle, two halvings coarser than the base lattice
void SculptAndMap(benchmark::State& state)
{
  StrokeOptions options;
  options.Coarsening = 2;
  EditAndMap(state, [&](const BSplineLattice& current) {
    return SculptAlongStroke(current, { Vector2(0.4, 0.5), Vector2(0.6, 0.52) },
      { Vector3(0, 0, 1e-3), Vector3(0, 0, 1e-3) }, options);
  });
}

// a twist of a small region around the middle
void TwistAndMap(benchmark::State& state)
{
  TwistOptions options;
  options.Handle = Vector2(0.5, 0.5);
  options.Angle = 0.01;
  options.Radius = 0.05;
  EditAndMap(
    state, [&](const BSplineLattice& current) { return TwistAroundHandle(current, options); });
}

// a handle dragged a little
void StretchAndMap(benchmark::State& state)
{
  StretchOptions options;
  options.Handle = Vector2(0.5, 0.5);
  options.Radius = 0.05;
  EditAndMap(state, [&](const BSplineLattice& current) {
    return StretchAtHandle(current, options, Vector3(0, 0, 1e-4));
  });
}

// the same twist over a region four times wider, made two levels coarser (hierarchical)
void TwistCoarseAndMap(benchmark::State& state)
{
  TwistOptions options;
  options.Handle = Vector2(0.5, 0.5);
  options.Angle = 0.01;
  options.Radius = 0.2;
  options.Coarsening = 2;
  EditAndMap(
    state, [&](const BSplineLattice& current) { return TwistAroundHandle(current, options); });
}

// pasting a piece of about 1% of the patch (its own points near the middle, lifted a little)
// onto the patch, then mapping the piece onto the base surface
void PasteAndMap(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  Points3 piece;
  for (std::size_t i = 0; i < f.Patch.Points.size(); ++i)
  {
    if ((f.Parameters.UV[i] - Vector2(0.5, 0.5)).norm() < 0.05)
    {
      piece.push_back(f.Patch.Points[i] + 1e-3 * f.Patch.Normals[i]);
    }
  }
  std::size_t covered = 0;
  for (auto _ : state)
  {
    const PatchPasteResult pasted =
      PastePatch(f.Fit.Lattice, f.Patch.Points, f.Parameters.UV, piece, {}, {});
    DetailMapping mapping(pasted.Detail.UV, pasted.Detail.Detail, pasted.Detail.NormalCoefficients);
    Points3 points;
    mapping.Map(f.Fit.Lattice, 1.0, points, nullptr);
    benchmark::DoNotOptimize(points.data());
    covered = pasted.CoveredCount;
  }
  state.counters["piece points"] = static_cast<double>(piece.size());
  state.counters["covered host points"] = static_cast<double>(covered);
  Counters(state, f.Patch.Points.size());
}

// resampling after a local stretch that pulls a small region out to about twice its area
void ResampleAfterStretch(benchmark::State& state)
{
  const Fixture& f = Get(state.range(0));
  StretchOptions options;
  options.Handle = Vector2(0.5, 0.5);
  options.Radius = 0.05;
  const BSplineLattice stretched = StretchAtHandle(f.Fit.Lattice, options, Vector3(0, 0, 0.05));
  DetailResamplingResult result;
  for (auto _ : state)
  {
    result = ResampleDetail(
      f.Fit.Lattice, stretched, f.Detail.UV, f.Detail.Detail, f.Detail.NormalCoefficients, {});
    benchmark::DoNotOptimize(result.UV.data());
  }
  state.counters["deformed region points"] = static_cast<double>(result.DeformedPoints);
  state.counters["inserted"] = static_cast<double>(result.Inserted);
  state.counters["thinned"] = static_cast<double>(result.Thinned);
  Counters(state, f.Patch.Points.size());
}

// A transfer between two patches of the same size end to end: both parameterized (hybrid, 10k
// points solved), both base surfaces fitted (4 levels), the source's detail extracted, the
// target's too (for the belt), mapped and blended. The split by stage goes into the counters.
void TransferBetweenTwoPatches(benchmark::State& state)
{
  const auto n = static_cast<int>(std::sqrt(state.range(0) / (M_PI / 4.0)));
  const auto source = synthetic::MakeDisk(n, static_cast<int>(M_PI * n), [](double x, double y) {
    const double bump = 0.004 * std::sin(50 * x) * std::sin(50 * y);
    return std::make_pair(Vector3(x, y, bump), Vector3(0, 0, 1));
  });
  const auto target =
    synthetic::MakeDisk(n, static_cast<int>(M_PI * n), synthetic::SphereCap(1.5), 0.3, 11);
  MeshlessParameterizationOptions parameterization;
  parameterization.SimplifiedPointCount = 10000;
  DetailTransferOptions options;
  options.Belt = BlendingFunction::Disk(Vector2(0.5, 0.5), 0.3, 0.45);
  using Clock = std::chrono::steady_clock;
  double parameterize = 0.0, transfer = 0.0;
  for (auto _ : state)
  {
    const auto start = Clock::now();
    const auto sourceUV =
      ParameterizeMeshless(source.Points, source.Normals, source.Boundary, parameterization);
    const auto targetUV =
      ParameterizeMeshless(target.Points, target.Normals, target.Boundary, parameterization);
    const auto middle = Clock::now();
    const auto result = TransferDetail(
      source.Points, sourceUV.UV, source.Normals, target.Points, targetUV.UV, options);
    benchmark::DoNotOptimize(result.Points.data());
    parameterize += std::chrono::duration<double>(middle - start).count();
    transfer += std::chrono::duration<double>(Clock::now() - middle).count();
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["parameterize both s"] = parameterize / runs;
  state.counters["fit, extract, map, blend s"] = transfer / runs;
  Counters(state, source.Points.size() + target.Points.size());
}

} // namespace

BENCHMARK(TransferBetweenTwoPatches)
  ->Arg(100000)
  ->Arg(500000)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(2);
BENCHMARK(TwistCoarseAndMap)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(PasteAndMap)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(ResampleAfterStretch)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(StretchAndMap)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(TwistAndMap)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(SculptAndMap)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(DirectFFDAndMap)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(KdTreeBuild)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(KdTreeNearest)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(SelectPatch)
  ->Args({ 100000, 0 })
  ->Args({ 100000, 1 })
  ->Args({ 1000000, 0 })
  ->Args({ 1000000, 1 })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(SelectReconstructedPatch)
  ->Args({ 100000, 10, 1 })
  ->Args({ 100000, 20, 1 })
  ->Args({ 100000, 30, 1 })
  ->Args({ 100000, 30, 0 })
  ->Unit(benchmark::kMillisecond);
BENCHMARK(ParameterizeHybrid)
  ->Arg(100000)
  ->Arg(131000)
  ->Arg(1000000)
  ->Unit(benchmark::kMillisecond);
BENCHMARK(ParameterizeDefault)
  ->Arg(100000)
  ->Arg(131000)
  ->Arg(1000000)
  ->Unit(benchmark::kMillisecond);
// the baseline of the hybrid scheme: every point solved (one run each, it is slow)
BENCHMARK(ParameterizeEveryPoint)
  ->Arg(100000)
  ->Arg(131000)
  ->Arg(1000000)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(1);
BENCHMARK(FitAllPoints)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(FitSimplifiedSubset)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(FitSixLevels)->Args({ 1000000, 0 })->Args({ 1000000, 1 })->Unit(benchmark::kMillisecond);
BENCHMARK(Extract)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(MapAll)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(MapAfterLocalEdit)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
