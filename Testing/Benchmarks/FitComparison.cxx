// The multilevel B-spline fit against ITK's (itk::BSplineScatteredDataPointSetToImageFilter, the
// same multilevel B-spline approximation of Lee, Wolberg and Shin) on the same points: a bumpy
// plane of 1M points over the unit square, 6 levels from one span (4 x 4 control points), the
// lattice only (no image sampled). Each reports the RMS distance of the points from its surface:
// the least-squares levels reach ITK's RMS with fewer levels, which is the comparison at equal
// RMS.
//   build/bin/PointDetailFitComparison   (built when ITK 5 is installed: libinsighttoolkit5-dev)
#include "MultilevelBSplineFit.h"
#include "SyntheticPatches.h"

#include <itkBSplineControlPointImageFunction.h>
#include <itkBSplineScatteredDataPointSetToImageFilter.h>
#include <itkImage.h>
#include <itkPointSet.h>
#include <itkVector.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

using namespace pointdetail;

namespace
{
const int Levels = 6;

using Value = itk::Vector<double, 3>;
using PointSet = itk::PointSet<Value, 2>;
using Image = itk::Image<Value, 2>;
using Fit = itk::BSplineScatteredDataPointSetToImageFilter<PointSet, Image>;

struct Data
{
  synthetic::GridPatch Grid;
  PointSet::Pointer Points;
};

const Data& Get(std::int64_t points)
{
  static std::map<std::int64_t, std::unique_ptr<Data>> cache;
  auto& entry = cache[points];
  if (!entry)
  {
    entry = std::make_unique<Data>();
    const int n = static_cast<int>(std::sqrt(static_cast<double>(points)));
    entry->Grid = synthetic::MakeBumpyGrid(n,
      { { 0.3, 0.3, 0.2, 0.05 }, { 0.7, 0.6, 0.25, -0.04 }, { 0.5, 0.5, 0.05, 0.01 },
        { 0.2, 0.8, 0.03, 0.005 } });
    entry->Points = PointSet::New();
    for (std::size_t i = 0; i < entry->Grid.Points.size(); ++i)
    {
      PointSet::PointType uv;
      uv[0] = entry->Grid.UV[i].x();
      uv[1] = entry->Grid.UV[i].y();
      Value p;
      for (int c = 0; c < 3; ++c)
      {
        p[c] = entry->Grid.Points[i][c];
      }
      entry->Points->SetPoint(i, uv);
      entry->Points->SetPointData(i, p);
    }
  }
  return *entry;
}

// RMS distance of every 10th point from the surface at its parameter
template <typename Evaluate>
double Rms(const Data& d, Evaluate evaluate)
{
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < d.Grid.Points.size(); i += 10, ++count)
  {
    sum += (evaluate(d.Grid.UV[i]) - d.Grid.Points[i]).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(count));
}

void PointDetailFit(benchmark::State& state)
{
  const Data& d = Get(state.range(0));
  MultilevelFitOptions options;
  options.NumberOfLevels = static_cast<int>(state.range(2));
  options.InitialSpansU = options.InitialSpansV = 1;
  options.Method = state.range(1) ? LevelFit::Approximation : LevelFit::LeastSquares;
  MultilevelFitResult fit;
  for (auto _ : state)
  {
    fit = FitMultilevelBSpline(d.Grid.UV, d.Grid.Points, {}, options);
    benchmark::DoNotOptimize(fit.Lattice.Points().data());
  }
  state.counters["rms"] =
    Rms(d, [&](const Vector2& uv) { return fit.Lattice.Evaluate(uv.x(), uv.y()); });
  state.SetLabel(state.range(1) ? "MBA levels" : "least-squares levels");
}

void ItkFit(benchmark::State& state)
{
  const Data& d = Get(state.range(0));
  Image::PointType origin;
  origin.Fill(0.0);
  Image::SpacingType spacing;
  spacing.Fill(1.0 / 255.0);
  Image::SizeType size;
  size.Fill(256);
  Fit::ArrayType controlPoints;
  controlPoints.Fill(4);
  Fit::Pointer fit;
  for (auto _ : state)
  {
    fit = Fit::New();
    fit->SetInput(d.Points);
    fit->SetOrigin(origin);
    fit->SetSpacing(spacing);
    fit->SetSize(size);
    fit->SetSplineOrder(3);
    fit->SetNumberOfControlPoints(controlPoints);
    fit->SetNumberOfLevels(Levels);
    fit->SetGenerateOutputImage(false);
    fit->Update();
    benchmark::DoNotOptimize(fit->GetPhiLattice());
  }
  using Function = itk::BSplineControlPointImageFunction<Image>;
  auto surface = Function::New();
  surface->SetSplineOrder(3);
  surface->SetOrigin(origin);
  surface->SetSpacing(spacing);
  surface->SetSize(size);
  surface->SetInputImage(fit->GetPhiLattice());
  state.counters["rms"] = Rms(d, [&](const Vector2& uv) {
    Function::PointType at;
    at[0] = uv.x();
    at[1] = uv.y();
    const auto p = surface->Evaluate(at);
    return Vector3(p[0], p[1], p[2]);
  });
  state.counters["threads"] = static_cast<double>(fit->GetNumberOfWorkUnits());
}

} // namespace

// (arguments: points, MBA levels or not, levels; fewer least-squares levels reach ITK's RMS)
BENCHMARK(PointDetailFit)
  ->Args({ 1000000, 0, Levels })
  ->Args({ 1000000, 1, Levels })
  ->Args({ 1000000, 0, Levels - 1 })
  ->Args({ 1000000, 0, Levels - 2 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(ItkFit)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

BENCHMARK_MAIN();
