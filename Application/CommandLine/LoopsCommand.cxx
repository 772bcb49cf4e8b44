// `pointdetail loops`: a patch of a mesh taken as a bare point cloud, parameterized with the
// polar loop and with the loop of the reconstructed rim, each judged by the mesh's own faces
// (which the pipeline never sees) and rendered to PNG, folded faces in red (the pictures of the
// README's note on the boundary loop).
#include "CommandSupport.h"
#include "Commands.h"
#include "ImageWriter.h"
#include "ModelHelpers.h"
#include "ModelJobOptions.h"
#include "OffscreenRendering.h"
#include "StageReporter.h"
#include "XDisplay.h"

#include "vtkMeshlessParameterization.h"
#include "vtkPointDetailArrays.h"
#include "vtkPointPatchSelection.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <utility>

namespace pointdetail::cli
{

namespace
{

// The mesh's faces among the patch points at their (u, v, 0), coloured grey, or red where they
// turn against the others in UV; `folded` receives how many do.
vtkSmartPointer<vtkPolyData> JudgedFaces(vtkPolyData* mesh, vtkPolyData* patch, vtkIdType& folded)
{
  vtkDataArray* ids = patch->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName());
  vtkDataArray* uv = patch->GetPointData()->GetArray(vtkPointDetailArrays::UVName());
  std::vector<vtkIdType> position(static_cast<std::size_t>(mesh->GetNumberOfPoints()), -1);
  for (vtkIdType i = 0; i < patch->GetNumberOfPoints(); ++i)
  {
    position[static_cast<std::size_t>(ids->GetTuple1(i))] = i;
  }
  vtkNew<vtkCellArray> faces;
  std::vector<double> turns;
  vtkIdType count = 0;
  const vtkIdType* polygon = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, polygon);)
  {
    for (vtkIdType k = 1; k + 1 < count; ++k) // (a fan of triangles)
    {
      const vtkIdType a = position[static_cast<std::size_t>(polygon[0])];
      const vtkIdType b = position[static_cast<std::size_t>(polygon[k])];
      const vtkIdType c = position[static_cast<std::size_t>(polygon[k + 1])];
      if (a < 0 || b < 0 || c < 0)
      {
        continue;
      }
      const double* pa = uv->GetTuple2(a);
      const double ua = pa[0], va = pa[1];
      const double* pb = uv->GetTuple2(b);
      const double ub = pb[0] - ua, vb = pb[1] - va;
      const double* pc = uv->GetTuple2(c);
      const double uc = pc[0] - ua, vc = pc[1] - va;
      turns.push_back(ub * vc - vb * uc);
      const vtkIdType cell[3] = { a, b, c };
      faces->InsertNextCell(3, cell);
    }
  }
  const auto up = std::count_if(turns.begin(), turns.end(), [](double t) { return t > 0; });
  const auto down = std::count_if(turns.begin(), turns.end(), [](double t) { return t < 0; });
  const double against = up >= down ? -1.0 : 1.0;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Folded");
  colors->SetNumberOfComponents(3);
  folded = 0;
  for (const double t : turns)
  {
    const bool bad = t * against > 0;
    folded += bad ? 1 : 0;
    colors->InsertNextTypedTuple(bad ? std::array<unsigned char, 3>{ 220, 40, 30 }.data()
                                     : std::array<unsigned char, 3>{ 205, 205, 205 }.data());
  }
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(patch->GetNumberOfPoints());
  for (vtkIdType i = 0; i < patch->GetNumberOfPoints(); ++i)
  {
    const double* p = uv->GetTuple2(i);
    points->SetPoint(i, p[0], p[1], 0.0);
  }
  auto judged = vtkSmartPointer<vtkPolyData>::New();
  judged->SetPoints(points);
  judged->SetPolys(faces);
  judged->GetCellData()->SetScalars(colors);
  return judged;
}

int RunLoops(const ModelJobOptions& o)
{
  const auto mesh = ReadInput(o.InputPath());
  if (mesh->GetNumberOfPolys() == 0)
  {
    throw CommandError("the input has no faces to judge the parameterization by: give a mesh");
  }
  const std::filesystem::path out = o.Output;
  std::filesystem::create_directories(out);
  StageReporter reporter(o.Quiet);
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  const auto seed = o.SeedOn(mesh);

  std::string error;
  if (!render::EnsureDisplay(error))
  {
    throw CommandError("cannot render the PNG images: " + error);
  }
  const ImageWriter png{ out, o.ImageSize };
  // the rim's polar loop, the reconstructed rim's, and (the default) the faces of the surface
  // reconstructed through the points
  const std::pair<const char*, bool> modes[] = { { "polar", false }, { "reconstructed", true },
    { "surface", true } };
  for (const auto& [name, reconstruct] : modes)
  {
    vtkNew<vtkPointPatchSelection> selection;
    selection->SetInputData(cloud);
    selection->SetSeedPoint(seed[0], seed[1], seed[2]);
    selection->SetRadius(o.RadiusOn(mesh));
    selection->SetReconstructBoundary(reconstruct);
    selection->SetReconstructSurface(std::string(name) == "surface");
    RunStage(reporter, std::string("select, ") + name + " loop", selection, cloud);
    vtkNew<vtkMeshlessParameterization> parameterization;
    parameterization->SetInputConnection(selection->GetOutputPort());
    parameterization->SetSimplifiedPointCount(2000);
    RunStage(reporter, std::string("parameterize, ") + name + " loop", parameterization, cloud);
    vtkPolyData* patch = parameterization->GetOutput();
    vtkIdType folded = 0;
    const auto flat = JudgedFaces(mesh, patch, folded);
    std::cout << name << " loop: " << folded << " of " << flat->GetNumberOfPolys()
              << " faces folded in UV\n";
    render::RenderItem item{ flat };
    item.Style = render::Representation::SurfaceWithEdges;
    item.ScalarArray = "Folded";
    item.Map = render::ColorMap::Direct;
    png(std::string("loop-") + name + ".png", { item }, {});
  }
  return 0;
}

} // namespace

Runner DeclareLoops(CLI::App& command)
{
  auto o = std::make_shared<ModelJobOptions>();
  o->Output = "pointdetail-loops";
  o->RadiusFraction = 0.12;
  o->Declare(command, "the mesh");
  return [o] { return RunLoops(*o); };
}

} // namespace pointdetail::cli
