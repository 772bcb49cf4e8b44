#include "EditorDocument.h"

#include "DirectFFD.h"
#include "HierarchicalEdit.h"
#include "PointSetIO.h"
#include "VtkMessageCapture.h"
#include "vtkBaseSurfaceSculpt.h"
#include "vtkBaseSurfaceTwist.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMeshlessParameterization.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPointDetailData.h"
#include "vtkPointPatchSelection.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkExecutive.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pointdetail::editor
{


// Updates `algorithm` with its error messages (vtkErrorMacro) caught into `error` instead of
// the output window, and its progress reported (and cancellable) through Progress; false when
// it failed.
bool EditorDocument::Run(vtkAlgorithm* algorithm, const std::string& stage, std::string& error) const
{
  struct Watch
  {
    const EditorDocument* Document;
    std::string Stage;
    bool Cancelled = false;
  } watch{ this, stage };
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&watch);
  progress->SetCallback([](vtkObject* caller, unsigned long, void* client, void* call) {
    auto* w = static_cast<Watch*>(client);
    if (call && w->Document->Progress && !w->Document->Progress(w->Stage, *static_cast<double*>(call)))
    {
      w->Cancelled = true;
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  });
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ProgressEvent, progress);
  io::detail::VtkMessages messages;
  bool ok = false;
  {
    const io::detail::MessageScope scope(algorithm, messages);
    ok = algorithm->GetExecutive()->Update() != 0;
  }
  algorithm->RemoveObserver(tag);
  algorithm->SetAbortExecute(0);
  if (watch.Cancelled)
  {
    error = "cancelled";
    algorithm->Modified(); // run again next time
    return false;
  }
  if (!ok || io::detail::Failed(messages, algorithm))
  {
    error = io::detail::Describe(messages, std::string(algorithm->GetClassName()) + " failed");
    return false;
  }
  return true;
}

EditorDocument::EditorDocument()
{
  this->Parameterization->SetInputConnection(this->Selection->GetOutputPort());
  this->Fit->SetInputConnection(this->Parameterization->GetOutputPort());
  this->Extraction->SetInputConnection(this->Parameterization->GetOutputPort());
  this->Extraction->SetLatticeConnection(this->Fit->GetOutputPort(0));
  this->Mapping->SetInputConnection(this->Extraction->GetOutputPort());
  // the mapping keeps its arrays and remaps only what an edit moves
  this->LatticeData = vtkSmartPointer<vtkPolyData>::New();
  this->Mapping->SetLatticeData(this->LatticeData);
  this->BaseMapping->SetInputConnection(this->Extraction->GetOutputPort());
  this->BaseMapping->SetLatticeData(this->LatticeData);
  this->BaseMapping->SetDetailScale(0.0);
}

EditorDocument::~EditorDocument() = default;

bool EditorDocument::Open(const std::string& path, std::string& error)
{
  auto data = io::ReadPointSet(path, error);
  if (!data)
  {
    return false;
  }
  this->SetModel(data, path);
  return true;
}

void EditorDocument::SetModel(vtkPolyData* model, const std::string& path)
{
  this->Loaded = model;
  this->FilePath = path;
  this->Selection->SetInputData(this->Loaded);
  this->PatchReady = this->BaseReady = this->Unsaved = false;
  this->Edited = nullptr;
  this->UpdateEditedModel();
  this->UndoStack.clear();
  this->RedoStack.clear();
}

void EditorDocument::KeepEdits()
{
  // the model the next patch is cut from is the edited one: edits made on earlier patches stay
  if (this->BaseReady && this->Edited && (this->Unsaved || this->CanUndo()))
  {
    auto working = vtkSmartPointer<vtkPolyData>::New();
    working->DeepCopy(this->Edited);
    this->Loaded = working;
    this->Selection->SetInputData(this->Loaded);
  }
}

bool EditorDocument::SelectPatch(const std::array<double, 3>& seed, double radius, std::string& error)
{
  if (!this->Loaded)
  {
    error = "open a model first";
    return false;
  }
  this->KeepEdits();
  this->Selection->SetInputData(this->Loaded);
  this->Selection->SetSelectionArrayName(nullptr);
  this->Selection->SetSeedPoint(seed.data());
  this->Selection->SetRadius(radius);
  this->PatchReady = this->Run(this->Selection, "selecting the patch", error);
  this->OrderRim();
  this->BaseReady = false;
  this->UpdateEditedModel();
  this->UndoStack.clear();
  this->RedoStack.clear();
  return this->PatchReady;
}

bool EditorDocument::SelectPainted(const std::vector<char>& painted, std::string& error)
{
  if (!this->Loaded || painted.size() != static_cast<std::size_t>(this->Loaded->GetNumberOfPoints()))
  {
    error = "paint on an opened model";
    return false;
  }
  this->KeepEdits();
  auto marked = vtkSmartPointer<vtkPolyData>::New();
  marked->ShallowCopy(this->Loaded);
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("Painted");
  mask->SetNumberOfValues(static_cast<vtkIdType>(painted.size()));
  for (std::size_t i = 0; i < painted.size(); ++i)
  {
    mask->SetValue(static_cast<vtkIdType>(i), painted[i] ? 1 : 0);
  }
  marked->GetPointData()->AddArray(mask);
  this->Selection->SetInputData(marked);
  this->Selection->SetSelectionArrayName("Painted");
  this->PatchReady = this->Run(this->Selection, "selecting the painted patch", error);
  this->OrderRim();
  this->BaseReady = false;
  this->UpdateEditedModel();
  this->UndoStack.clear();
  this->RedoStack.clear();
  return this->PatchReady;
}

vtkPolyData* EditorDocument::Patch() const
{
  return this->Selection->GetOutput();
}

bool EditorDocument::BuildBaseSurface(int levels, std::string& error)
{
  if (!this->PatchReady)
  {
    error = "select a patch first";
    return false;
  }
  const vtkIdType n = this->Patch()->GetNumberOfPoints();
  this->Parameterization->SetSimplifiedPointCount(n >= 5000 ? static_cast<int>(std::min<vtkIdType>(20000, n / 5)) : 0);
  this->Fit->SetNumberOfLevels(levels);
  if (!this->Run(this->Parameterization, "parameterizing", error) || !this->Run(this->Fit, "fitting", error) ||
    !this->Run(this->Extraction, "extracting the detail", error))
  {
    this->BaseReady = false;
    return false;
  }
  if (!vtkPointDetailData::ReadLattice(this->Fit->GetOutput(0), this->Current, error))
  {
    this->BaseReady = false;
    return false;
  }
  this->LatticeData->DeepCopy(this->Fit->GetOutput(0));
  this->Mapping->Modified();
  this->SurfaceHandles.clear();
  this->BaseReady = this->Run(this->Mapping, "mapping", error);
  this->UpdateEditedModel();
  this->UndoStack.clear();
  this->RedoStack.clear();
  return this->BaseReady;
}

vtkPolyData* EditorDocument::EditedPatch() const
{
  return this->Mapping->GetOutput();
}

vtkPolyData* EditorDocument::Detail() const
{
  return this->Extraction->GetOutput();
}

vtkPolyData* EditorDocument::BaseSurface() const
{
  if (this->BaseReady)
  {
    this->BaseMapping->Update();
  }
  return this->BaseMapping->GetOutput();
}

void EditorDocument::OrderRim()
{
  // once per patch: the boundary is drawn at every step of a drag
  this->RimOrder.clear();
  vtkDataArray* order = this->PatchReady ? this->Patch()->GetPointData()->GetArray("BoundaryIndex") : nullptr;
  std::vector<std::pair<double, vtkIdType>> rim;
  for (vtkIdType i = 0; order && i < order->GetNumberOfTuples(); ++i)
  {
    if (order->GetTuple1(i) >= 0)
    {
      rim.emplace_back(order->GetTuple1(i), i);
    }
  }
  std::sort(rim.begin(), rim.end());
  for (const auto& r : rim)
  {
    this->RimOrder.push_back(r.second);
  }
}

vtkSmartPointer<vtkPolyData> EditorDocument::Boundary() const
{
  auto loop = vtkSmartPointer<vtkPolyData>::New();
  if (!this->PatchReady || this->RimOrder.empty())
  {
    return loop;
  }
  vtkPolyData* patch = this->BaseReady ? this->EditedPatch() : this->Patch();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(static_cast<vtkIdType>(this->RimOrder.size() + 1));
  for (vtkIdType i : this->RimOrder)
  {
    line->InsertCellPoint(points->InsertNextPoint(patch->GetPoint(i)));
  }
  line->InsertCellPoint(0);
  loop->SetPoints(points);
  loop->SetLines(line);
  return loop;
}

vtkPolyData* EditorDocument::EditedModel() const
{
  return this->Edited;
}

void EditorDocument::UpdateEditedModel()
{
  if (!this->Loaded)
  {
    return;
  }
  if (!this->Edited || this->Edited->GetNumberOfPoints() != this->Loaded->GetNumberOfPoints())
  {
    this->Edited = vtkSmartPointer<vtkPolyData>::New();
    this->Edited->ShallowCopy(this->Loaded);
    vtkNew<vtkPoints> points; // its own, in double precision, written in place by every edit
    points->SetDataTypeToDouble();
    points->DeepCopy(this->Loaded->GetPoints());
    this->Edited->SetPoints(points);
  }
  auto* to = vtkDoubleArray::SafeDownCast(this->Edited->GetPoints()->GetData());
  vtkPolyData* patch = this->BaseReady ? this->EditedPatch() : nullptr;
  auto* from = patch ? vtkDoubleArray::SafeDownCast(patch->GetPoints()->GetData()) : nullptr;
  auto* ids = patch ? vtkIdTypeArray::SafeDownCast(patch->GetPointData()->GetArray("OriginalIds")) : nullptr;
  if (to && from && ids)
  {
    double* out = to->GetPointer(0);
    const double* in = from->GetPointer(0);
    const vtkIdType* id = ids->GetPointer(0);
    for (vtkIdType i = 0; i < patch->GetNumberOfPoints(); ++i)
    {
      std::copy(in + 3 * i, in + 3 * i + 3, out + 3 * id[i]);
    }
  }
  else if (patch)
  {
    vtkDataArray* anyIds = patch->GetPointData()->GetArray("OriginalIds");
    for (vtkIdType i = 0; anyIds && i < patch->GetNumberOfPoints(); ++i)
    {
      this->Edited->GetPoints()->SetPoint(static_cast<vtkIdType>(anyIds->GetTuple1(i)), patch->GetPoint(i));
    }
  }
  else
  {
    this->Edited->GetPoints()->DeepCopy(this->Loaded->GetPoints());
  }
  this->Edited->GetPoints()->Modified();
}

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
  vtkDataArray* uv = patch->GetPointData()->GetArray("UV");
  vtkIdType best = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (vtkIdType i = 0; i < patch->GetNumberOfPoints(); ++i)
  {
    double p[3];
    patch->GetPoint(i, p);
    const double d = std::hypot(p[0] - near[0], p[1] - near[1], p[2] - near[2]);
    if (d < nearest)
    {
      nearest = d;
      best = i;
    }
  }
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
    const Vector3 target = static_cast<int>(h) == k ? Vector3(position[0], position[1], position[2])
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

void EditorDocument::Record(const BSplineLattice& before)
{
  this->UndoStack.push_back(before);
  this->RedoStack.clear();
  this->Unsaved = true;
}

bool EditorDocument::Twist(const std::array<double, 3>& at, double degrees, double radius, std::string& error)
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
  BSplineLattice twisted;
  if (!this->Run(twist, "twisting", error) || !vtkPointDetailData::ReadLattice(twist->GetOutput(), twisted, error))
  {
    return false;
  }
  const BSplineLattice before = this->Current;
  this->SetLattice(twisted);
  this->Record(before);
  return true;
}

bool EditorDocument::Sculpt(
  const std::vector<std::array<double, 3>>& stroke, double strength, double width, std::string& error)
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
  BSplineLattice sculpted;
  if (!this->Run(sculpt, "sculpting", error) || !vtkPointDetailData::ReadLattice(sculpt->GetOutput(), sculpted, error))
  {
    return false;
  }
  const BSplineLattice before = this->Current;
  this->SetLattice(sculpted);
  this->Record(before);
  return true;
}

void EditorDocument::Undo()
{
  if (this->UndoStack.empty())
  {
    return;
  }
  this->RedoStack.push_back(this->Current);
  const BSplineLattice previous = this->UndoStack.back();
  this->UndoStack.pop_back();
  this->SetLattice(previous);
}

void EditorDocument::Redo()
{
  if (this->RedoStack.empty())
  {
    return;
  }
  this->UndoStack.push_back(this->Current);
  const BSplineLattice next = this->RedoStack.back();
  this->RedoStack.pop_back();
  this->SetLattice(next);
}

void EditorDocument::SetLattice(const BSplineLattice& lattice)
{
  this->Current = lattice;
  vtkPointDetailData::UpdateLatticePoints(lattice, this->LatticeData);
  this->Mapping->Update(); // incremental: only the points the changed control points carry
  this->UpdateEditedModel();
}

bool EditorDocument::Save(const std::string& path, std::string& error)
{
  if (!this->Loaded)
  {
    error = "nothing to save";
    return false;
  }
  if (!io::WritePointSet(this->EditedModel(), path, error))
  {
    return false;
  }
  this->Unsaved = false;
  return true;
}

} // namespace pointdetail::editor
