// The editor's document: the edits of the base surface (lattice handles, surface handles for
// direct FFD, twist, sculpting strokes, stretch), each one undoable edit.
#include "EditorDocument.h"

#include "DirectFFD.h"
#include "DocumentPoints.h"
#include "HierarchicalEdit.h"
#include "vtkBaseSurfaceSculpt.h"
#include "vtkBaseSurfaceStretch.h"
#include "vtkBaseSurfaceTwist.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkPointDetailArrays.h"
#include "vtkPointDetailData.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>

namespace pointdetail::editor
{

using namespace document;

int EditorDocument::HandleLevels() const
{
  return this->BaseReady ? MaximumCoarsening(this->Current) + 1 : 0;
}

std::array<int, 2> EditorDocument::HandleCount(int level) const
{
  // the coarse control points over the domain's knots (the border ones lie a span outside)
  const auto count = CoarseHandleCount(this->Current, level);
  return { count[0] - 2, count[1] - 2 };
}

std::vector<std::array<double, 3>> EditorDocument::HandlePositions(int level) const
{
  std::vector<std::array<double, 3>> positions;
  if (!this->BaseReady || level < 0 || level >= this->HandleLevels())
  {
    return positions;
  }
  const auto count = this->HandleCount(level);
  for (int j = 0; j < count[1]; ++j)
  {
    for (int i = 0; i < count[0]; ++i)
    {
      const Vector3 p = CoarseHandlePosition(this->Current, level, i + 1, j + 1);
      positions.push_back({ p.x(), p.y(), p.z() });
    }
  }
  return positions;
}

bool EditorDocument::AddSurfaceHandle(const std::array<double, 3>& near, std::string& error)
{
  if (!this->BaseReady)
  {
    error = "build the base surface first";
    return false;
  }
  vtkPolyData* patch = this->EditedPatch();
  vtkDataArray* uv = patch->GetPointData()->GetArray(vtkPointDetailArrays::UVName());
  const vtkIdType best = NearestPoint(patch, near);
  const double nearest =
    best < 0 ? 0.0 : (PointOf(patch, best) - Vector3(near[0], near[1], near[2])).norm();
  if (best < 0 || !uv || nearest > 0.05 * std::sqrt(patch->GetLength2()))
  {
    error = "a surface handle goes on the patch: pick a point of it";
    return false;
  }
  this->SurfaceHandles.emplace_back(uv->GetComponent(best, 0), uv->GetComponent(best, 1));
  return true;
}

std::vector<std::array<double, 3>> EditorDocument::SurfaceHandlePositions() const
{
  std::vector<std::array<double, 3>> positions;
  for (const auto& q : this->SurfaceHandles)
  {
    const Vector3 p = this->Current.Evaluate(q.x(), q.y());
    positions.push_back({ p.x(), p.y(), p.z() });
  }
  return positions;
}

void EditorDocument::DragSurfaceHandle(int k, const std::array<double, 3>& position)
{
  if (!this->BaseReady || k < 0 || k >= static_cast<int>(this->SurfaceHandles.size()))
  {
    return;
  }
  std::vector<SurfaceConstraint> constraints;
  for (std::size_t h = 0; h < this->SurfaceHandles.size(); ++h)
  {
    const Vector2& q = this->SurfaceHandles[h];
    const Vector3 target = static_cast<int>(h) == k
      ? Vector3(position[0], position[1], position[2])
      : this->DragStart.Evaluate(q.x(), q.y()); // pinned
    constraints.push_back({ q, target });
  }
  try
  {
    this->SetLattice(ApplyDirectFFD(this->DragStart, constraints));
  }
  catch (const std::exception&)
  {
    // two handles on one surface point: the drag has no solution; the surface stays
  }
}

void EditorDocument::BeginDrag()
{
  this->DragStart = this->Current;
  if (this->BaseReady)
  {
    this->StretchStart = vtkSmartPointer<vtkPolyData>::New();
    this->StretchStart->DeepCopy(this->LatticeData);
  }
}

void EditorDocument::DragHandle(int level, int k, const std::array<double, 3>& position)
{
  if (!this->BaseReady || level < 0 || level >= this->HandleLevels())
  {
    return;
  }
  const auto count = this->HandleCount(level);
  const int i = k % count[0] + 1, j = k / count[0] + 1;
  const Vector3 start = CoarseHandlePosition(this->DragStart, level, i, j);
  const Vector3 to(position[0], position[1], position[2]);
  this->SetLattice(MoveCoarseHandle(this->DragStart, level, i, j, to - start));
}

void EditorDocument::EndDrag()
{
  if (this->Current.Points() != this->DragStart.Points())
  {
    this->Record(this->DragStart);
  }
}

bool EditorDocument::Twist(
  const std::array<double, 3>& at, double degrees, double radius, std::string& error)
{
  if (!this->BaseReady)
  {
    error = "build the base surface first";
    return false;
  }
  vtkNew<vtkBaseSurfaceTwist> twist;
  twist->SetInputData(this->LatticeData);
  twist->SetHandlePoint(at.data());
  twist->SetAngle(degrees);
  twist->SetRadius(radius);
  return this->TakeEdit(twist, "twisting", true, error);
}

bool EditorDocument::Sculpt(const std::vector<std::array<double, 3>>& stroke, double strength,
  double width, std::string& error)
{
  if (!this->BaseReady)
  {
    error = "build the base surface first";
    return false;
  }
  vtkNew<vtkPoints> points;
  for (const auto& p : stroke)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkPolyData> polyline;
  polyline->SetPoints(points);
  vtkNew<vtkBaseSurfaceSculpt> sculpt;
  sculpt->SetInputData(this->LatticeData);
  sculpt->SetStrokeData(polyline);
  sculpt->SetStrength(strength);
  sculpt->SetWidth(width);
  return this->TakeEdit(sculpt, "sculpting", true, error);
}

bool EditorDocument::DragStretch(const std::array<double, 3>& from, const std::array<double, 3>& to,
  double radius, std::string& error)
{
  if (!this->BaseReady || !this->StretchStart)
  {
    error = "build the base surface first";
    return false;
  }
  vtkNew<vtkBaseSurfaceStretch> stretch;
  stretch->SetInputData(this->StretchStart);
  stretch->SetHandlePoint(from.data());
  stretch->SetMove(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
  stretch->SetRadius(radius);
  return this->TakeEdit(stretch, "stretching", false, error); // (EndDrag records the drag)
}

bool EditorDocument::TakeEdit(
  vtkPolyDataAlgorithm* edit, const std::string& stage, bool record, std::string& error)
{
  BSplineLattice edited;
  if (!this->Run(edit, stage, error) ||
    !vtkPointDetailData::ReadLattice(edit->GetOutput(), edited, error))
  {
    return false;
  }
  if (!record)
  {
    this->SetLattice(edited); // (a drag's step: no copy of the lattice it leaves)
    return true;
  }
  const BSplineLattice before = this->Current;
  this->SetLattice(edited);
  this->Record(before);
  return true;
}

} // namespace pointdetail::editor
