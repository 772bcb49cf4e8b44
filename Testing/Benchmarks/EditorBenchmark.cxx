// The editor's interactive loop on a 1M-point cloud: one handle drag step (the lattice edit, the
// mapping of the points it moves, the edited model the view shows brought up to date) and,
// separately, the frame: the million points rendered with software OpenGL under Xvfb, as the
// editor draws them (spheres) and as plain points. And a long stage, building the base surface of
// a half-million-point patch: its time, and the longest wait between two of its progress
// reports (the window's event loop is served at each).
#include "EditorDocument.h"
#include "OffscreenRendering.h"
#include "SyntheticPatches.h"
#include "XDisplay.h"

#include <benchmark/benchmark.h>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

using namespace pointdetail;

namespace
{
// a bumpy square of n points, the patch its middle (about half of it)
struct Scene
{
  editor::EditorDocument Document;
  int Level = 2;
  int Handle = 0;
  std::array<double, 3> Start{};
};

Scene& Get(std::int64_t points)
{
  static std::map<std::int64_t, std::unique_ptr<Scene>> scenes;
  auto& scene = scenes[points];
  if (!scene)
  {
    scene = std::make_unique<Scene>();
    const int n = static_cast<int>(std::sqrt(static_cast<double>(points)));
    const auto grid = synthetic::MakeBumpyGrid(n, { { 0.5, 0.5, 0.1, 0.02 } }, 0.3);
    vtkNew<vtkPoints> p;
    p->SetDataTypeToDouble();
    vtkNew<vtkCellArray> verts;
    for (const auto& q : grid.Points)
    {
      const vtkIdType id = p->InsertNextPoint(
        q.x(), q.y(), q.z() + 0.002 * std::sin(80 * q.x()) * std::sin(80 * q.y()));
      verts->InsertNextCell(1, &id);
    }
    auto model = vtkSmartPointer<vtkPolyData>::New();
    model->SetPoints(p);
    model->SetVerts(verts);
    scene->Document.SetModel(model, "synthetic");
    std::string error;
    if (!scene->Document.SelectPatch({ 0.5, 0.5, 0.0 }, 0.4, error) ||
      !scene->Document.BuildBaseSurface(6, error))
    {
      std::cerr << error << "\n";
      std::abort();
    }
    const auto count = scene->Document.HandleCount(scene->Level);
    scene->Handle = count[0] / 2 + (count[1] / 2) * count[0];
    scene->Start =
      scene->Document.HandlePositions(scene->Level)[static_cast<std::size_t>(scene->Handle)];
  }
  return *scene;
}

// one step of a drag: the handle moves, the patch follows (incremental mapping), and the
// model as the view draws it is brought up to date
void DragUpdate(benchmark::State& state)
{
  Scene& scene = Get(state.range(0));
  scene.Document.BeginDrag();
  int step = 0;
  for (auto _ : state)
  {
    auto to = scene.Start;
    to[2] += 0.001 * (++step % 20);
    scene.Document.DragHandle(scene.Level, scene.Handle, to);
    benchmark::DoNotOptimize(scene.Document.EditedModel()->GetPoints());
  }
  scene.Document.EndDrag();
  state.counters["patch points"] = static_cast<double>(scene.Document.Patch()->GetNumberOfPoints());
}

// the base surface built again (parameterization of the simplified set, embedding, fit,
// extraction, mapping), timing the gaps between progress reports
void BuildBaseSurface(benchmark::State& state)
{
  Scene& scene = Get(state.range(0));
  double longest = 0.0;
  int reports = 0;
  auto last = std::chrono::steady_clock::now();
  scene.Document.Progress = [&](const std::string&, double) {
    const auto now = std::chrono::steady_clock::now();
    longest = std::max(longest, std::chrono::duration<double, std::milli>(now - last).count());
    last = now;
    ++reports;
    return true;
  };
  for (auto _ : state)
  {
    std::string error;
    state.PauseTiming();
    scene.Document.SelectPatch({ 0.5, 0.5, 0.0 }, 0.4, error); // a new patch: nothing cached
    longest = 0.0;
    reports = 0;
    state.ResumeTiming();
    last = std::chrono::steady_clock::now();
    if (!scene.Document.BuildBaseSurface(6, error))
    {
      state.SkipWithError(error.c_str());
    }
  }
  scene.Document.Progress = nullptr;
  state.counters["longest wait ms"] = longest;
  state.counters["reports"] = reports;
  state.counters["patch points"] = static_cast<double>(scene.Document.Patch()->GetNumberOfPoints());
}

// one frame of the million points (software OpenGL under Xvfb)
void Frame(benchmark::State& state, bool spheres)
{
  Scene& scene = Get(state.range(0));
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(scene.Document.EditedModel());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetRepresentationToPoints();
  actor->GetProperty()->SetRenderPointsAsSpheres(spheres);
  actor->GetProperty()->SetPointSize(3);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(1000, 700);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();
  for (auto _ : state)
  {
    actor->RotateZ(0.5); // a new view each frame
    window->Render();
  }
}
} // namespace

BENCHMARK(DragUpdate)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BuildBaseSurface)
  ->Arg(1000000)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(1)
  ->UseRealTime();
BENCHMARK_CAPTURE(Frame, spheres, true)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Frame, points, false)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  std::string error;
  if (!render::EnsureDisplay(error))
  {
    std::cerr << error << "\n";
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
