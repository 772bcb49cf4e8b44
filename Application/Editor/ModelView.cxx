#include "ModelView.h"

#include "EditorDocument.h"
#include "vtkPointDetailArrays.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkWorldPointPicker.h>

#include <algorithm>
#include <cmath>

namespace pointdetail::editor
{

namespace
{
void DrawAsSpheres(vtkActor* actor, double size, double r, double g, double b)
{
  actor->GetProperty()->SetRepresentationToPoints(); // meshes too: points are what is edited
  actor->GetProperty()->SetRenderPointsAsSpheres(true);
  actor->GetProperty()->SetPointSize(size);
  actor->GetProperty()->SetColor(r, g, b);
}
} // namespace

ModelView::ModelView()
{
  this->Scene->SetBackground(1.0, 1.0, 1.0);
  this->ModelActor->SetMapper(this->ModelMapper);
  DrawAsSpheres(this->ModelActor, 4.0, 0.75, 0.75, 0.75);
  this->ModelActor->VisibilityOff();
  this->PatchActor->SetMapper(this->PatchMapper);
  DrawAsSpheres(this->PatchActor, 5.0, 0.9, 0.45, 0.2);
  this->PatchActor->VisibilityOff();
  this->BoundaryActor->SetMapper(this->BoundaryMapper);
  this->BoundaryActor->GetProperty()->SetColor(0.1, 0.6, 0.2);
  this->BoundaryActor->GetProperty()->SetLineWidth(3.0);
  this->BoundaryActor->GetProperty()->SetRenderLinesAsTubes(true);
  this->BoundaryActor->VisibilityOff();
  this->MarkActor->SetMapper(this->MarkMapper);
  DrawAsSpheres(this->MarkActor, 12.0, 0.95, 0.8, 0.1);
  this->MarkActor->PickableOff();
  this->MarkActor->VisibilityOff();
  for (vtkActor* actor : { this->ModelActor.Get(), this->PatchActor.Get(),
         this->BoundaryActor.Get(), this->MarkActor.Get() })
  {
    this->Scene->AddActor(actor);
  }
}

ModelView::~ModelView() = default;

void ModelView::Update(const EditorDocument& document, Show show)
{
  vtkPolyData* model = document.Model();
  this->ModelActor->SetVisibility(model != nullptr);
  if (!model)
  {
    this->PatchActor->VisibilityOff();
    this->BoundaryActor->VisibilityOff();
    return;
  }
  const bool edited = document.HasBaseSurface();
  this->ModelMapper->SetInputData(
    edited && show != Show::Original ? document.EditedModel() : model);
  this->ModelMapper->ScalarVisibilityOff();
  if (!document.HasPatch())
  {
    this->PatchActor->VisibilityOff();
    this->BoundaryActor->VisibilityOff();
    return;
  }
  vtkPolyData* shown = !edited || show == Show::Original ? document.Patch()
    : show == Show::BaseSurface                          ? document.BaseSurface()
                                                         : document.EditedPatch();
  this->PatchMapper->SetInputData(shown);
  const bool byDetail = edited && show == Show::DetailHeight;
  this->PatchMapper->SetScalarVisibility(byDetail);
  if (byDetail)
  {
    this->PatchMapper->SetScalarModeToUsePointFieldData();
    this->PatchMapper->ColorByArrayComponent(vtkPointDetailArrays::DetailName(), 2);
    double range[2];
    document.EditedPatch()
      ->GetPointData()
      ->GetArray(vtkPointDetailArrays::DetailName())
      ->GetRange(range, 2);
    const double extent = std::max(std::abs(range[0]), std::abs(range[1]));
    this->PatchMapper->SetScalarRange(-extent, extent);
  }
  this->PatchActor->VisibilityOn();
  this->BoundaryMapper->SetInputData(document.Boundary());
  this->BoundaryActor->VisibilityOn();
}

void ModelView::SetMarks(const std::vector<std::array<double, 3>>& marks)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  for (const auto& p : marks)
  {
    const vtkIdType id = points->InsertNextPoint(p.data());
    verts->InsertNextCell(1, &id);
  }
  vtkNew<vtkPolyData> shown;
  shown->SetPoints(points);
  shown->SetVerts(verts);
  this->MarkMapper->SetInputData(shown);
  this->MarkActor->SetVisibility(!marks.empty());
}

vtkPolyData* ModelView::Drawn() const
{
  return this->ModelActor->GetVisibility()
    ? vtkPolyData::SafeDownCast(this->ModelMapper->GetInput())
    : nullptr;
}

vtkPolyData* ModelView::DrawnPatch() const
{
  return this->PatchActor->GetVisibility()
    ? vtkPolyData::SafeDownCast(this->PatchMapper->GetInput())
    : nullptr;
}

bool ModelView::ColoursByDetailHeight() const
{
  return this->DrawnPatch() && this->PatchMapper->GetScalarVisibility();
}

vtkStaticPointLocator* ModelView::Locator() const
{
  vtkPolyData* drawn = this->Drawn();
  if (drawn && (drawn != this->Located || drawn->GetPoints()->GetMTime() > this->LocatedTime))
  {
    this->PointLocator->SetDataSet(drawn);
    this->PointLocator->BuildLocator();
    this->Located = drawn;
    this->LocatedTime = drawn->GetPoints()->GetMTime();
  }
  return drawn ? this->PointLocator.GetPointer() : nullptr;
}

bool ModelView::Pick(int x, int y, std::array<double, 3>& point) const
{
  vtkPolyData* drawn = this->Drawn();
  if (!drawn || drawn->GetNumberOfPoints() == 0)
  {
    return false;
  }
  vtkNew<vtkWorldPointPicker> picker;
  picker->Pick(x, y, 0, this->Scene);
  double hit[3];
  picker->GetPickPosition(hit);
  const vtkIdType best = this->Locator()->FindClosestPoint(hit);
  if (best < 0)
  {
    return false;
  }
  double p[3];
  drawn->GetPoint(best, p);
  // on the background the depth is the far plane's: nothing there
  if (std::hypot(p[0] - hit[0], p[1] - hit[1], p[2] - hit[2]) > 0.02 * drawn->GetLength())
  {
    return false;
  }
  std::copy(p, p + 3, point.begin());
  return true;
}

} // namespace pointdetail::editor
