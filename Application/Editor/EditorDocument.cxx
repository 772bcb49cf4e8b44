#include "EditorDocument.h"

#include "DirectFFD.h"
#include "HierarchicalEdit.h"
#include "ModelRecomposition.h"
#include "PastePlacement.h"
#include "PatchWriteBack.h"
#include "PointSetIO.h"
#include "VtkMessageCapture.h"
#include "vtkBaseSurfaceSculpt.h"
#include "vtkBaseSurfaceStretch.h"
#include "vtkBaseSurfaceTwist.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkGeometricDetailTransfer.h"
#include "vtkMeshlessParameterization.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPatchPaste.h"
#include "vtkPointDetailArrays.h"
#include "vtkPointDetailData.h"
#include "vtkPointPatchSelection.h"

#include <vtkAppendPolyData.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pointdetail::editor
{

namespace
{
// the paper's acceleration on large patches: a fifth of the points (at most 20000) solved, the
// rest embedded
void SimplifyLargePatches(vtkMeshlessParameterization* parameterization, vtkIdType n)
{
  parameterization->SetSimplifiedPointCount(
    n >= 5000 ? static_cast<int>(std::min<vtkIdType>(20000, n / 5)) : 0);
}

vtkSmartPointer<vtkPolyData> PointSet(const std::vector<std::array<double, 3>>& points)
{
  vtkNew<vtkPoints> coordinates;
  for (const auto& p : points)
  {
    coordinates->InsertNextPoint(p.data());
  }
  auto set = vtkSmartPointer<vtkPolyData>::New();
  set->SetPoints(coordinates);
  return set;
}

vtkIdType NearestPoint(vtkPolyData* points, const std::array<double, 3>& to)
{
  vtkIdType best = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const double d = std::hypot(p[0] - to[0], p[1] - to[1], p[2] - to[2]);
    if (d < nearest)
    {
      nearest = d;
      best = i;
    }
  }
  return best;
}

Vector3 PointOf(vtkPolyData* points, vtkIdType i)
{
  double p[3];
  points->GetPoint(i, p);
  return Vector3(p[0], p[1], p[2]);
}

Vector3 TupleOf(vtkDataArray* array, vtkIdType i)
{
  return Vector3(array->GetComponent(i, 0), array->GetComponent(i, 1), array->GetComponent(i, 2));
}

// `piece` (with its normals, if any) moved by PlacePatch from its rim (the points `rim`) onto
// `target` (a point and its normal)
vtkSmartPointer<vtkPolyData> Placed(vtkPolyData* piece, const std::vector<vtkIdType>& rim,
  const std::pair<Vector3, Vector3>& target, double degrees, double scale)
{
  Points3 loop;
  for (vtkIdType i : rim)
  {
    loop.push_back(PointOf(piece, i));
  }
  Vector3 facing = Vector3::Zero();
  vtkDataArray* normals = piece->GetPointData()->GetNormals();
  for (vtkIdType i = 0; normals && i < piece->GetNumberOfPoints(); ++i)
  {
    facing += TupleOf(normals, i);
  }
  const PastePlacement placement =
    PlacePatch(loop, facing, target.first, target.second, degrees, scale);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> placedNormals;
  placedNormals->SetName(vtkPointDetailArrays::NormalsName());
  placedNormals->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
  {
    points->InsertNextPoint(placement.Point(PointOf(piece, i)).data());
    if (normals)
    {
      placedNormals->InsertNextTuple(placement.Normal(TupleOf(normals, i)).data());
    }
  }
  auto placed = vtkSmartPointer<vtkPolyData>::New();
  placed->SetPoints(points);
  if (normals)
  {
    placed->GetPointData()->SetNormals(placedNormals);
  }
  return placed;
}
} // namespace

// Updates `algorithm` with its error messages (vtkErrorMacro) caught into `error` instead of
// the output window, and its progress reported (and cancellable) through Progress; false when
// it failed.
bool EditorDocument::Run(
  vtkAlgorithm* algorithm, const std::string& stage, std::string& error) const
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
    if (call && w->Document->Progress &&
      !w->Document->Progress(w->Stage, *static_cast<double*>(call)))
    {
      w->Cancelled = true;
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  });
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ProgressEvent, progress);
  const io::VtkMessageCapture messages(algorithm);
  const bool ok = algorithm->GetExecutive()->Update() != 0 && !messages.Failed(algorithm);
  algorithm->RemoveObserver(tag);
  algorithm->SetAbortExecute(0);
  if (watch.Cancelled)
  {
    error = "cancelled";
    algorithm->Modified(); // run again next time
    return false;
  }
  if (!ok)
  {
    error = messages.Describe(std::string(algorithm->GetClassName()) + " failed");
    return false;
  }
  return true;
}

struct EditorDocument::State
{
  vtkSmartPointer<vtkPolyData> Model;
  vtkSmartPointer<vtkPolyData> Patch;
  vtkSmartPointer<vtkPolyData> Detail;
  BSplineLattice Lattice;
  std::vector<Vector2> SurfaceHandles;
  bool PatchReady;
  bool BaseReady;
};

EditorDocument::EditorDocument()
{
  // the stages hand over data sets, not connections: a state taken back from the history
  // starts the pipeline where it was
  this->PatchData = vtkSmartPointer<vtkPolyData>::New();
  this->Parameterization->SetInputData(this->PatchData);
  this->Fit->SetInputConnection(this->Parameterization->GetOutputPort());
  this->Extraction->SetInputConnection(this->Parameterization->GetOutputPort());
  this->Extraction->SetLatticeConnection(this->Fit->GetOutputPort(0));
  // the mapping keeps its arrays and remaps only what an edit moves
  this->LatticeData = vtkSmartPointer<vtkPolyData>::New();
  this->Mapping->SetLatticeData(this->LatticeData);
  this->BaseMapping->SetLatticeData(this->LatticeData);
  this->BaseMapping->SetDetailScale(0.0);
}

std::shared_ptr<const EditorDocument::State> EditorDocument::Capture() const
{
  return std::make_shared<const State>(State{ this->Loaded, this->PatchData, this->DetailData,
    this->Current, this->SurfaceHandles, this->PatchReady, this->BaseReady });
}

void EditorDocument::Restore(const State& state)
{
  this->Loaded = state.Model;
  this->Selection->SetInputData(this->Loaded);
  this->SetPatch(state.PatchReady ? state.Patch.Get() : nullptr,
    state.BaseReady ? state.Detail.Get() : nullptr, &state.Lattice);
  this->SurfaceHandles = state.SurfaceHandles;
}

EditorDocument::Step EditorDocument::Apply(const Step& step)
{
  if (const auto* lattice = std::get_if<BSplineLattice>(&step))
  {
    Step reverse = this->Current;
    this->SetLattice(*lattice);
    return reverse;
  }
  Step reverse = this->Capture();
  this->Restore(*std::get<std::shared_ptr<const State>>(step));
  return reverse;
}

bool EditorDocument::PatchEdited() const
{
  // lattice edits are of the current patch only: another patch, a paste or a transfer records
  // the state first
  const Step* latest = this->History.Latest();
  return latest && std::holds_alternative<BSplineLattice>(*latest);
}

void EditorDocument::RecordState()
{
  this->History.Record(this->Capture());
}

void EditorDocument::SetPatch(
  vtkPolyData* patch, vtkPolyData* detail, const BSplineLattice* lattice)
{
  this->PatchReady = patch != nullptr;
  this->PatchData = patch ? patch : vtkSmartPointer<vtkPolyData>::New().Get();
  this->Parameterization->SetInputData(this->PatchData);
  this->OrderRim();
  this->SurfaceHandles.clear();
  this->BaseReady = patch && detail && lattice;
  this->DetailData = this->BaseReady ? detail : nullptr;
  if (this->BaseReady)
  {
    this->Current = *lattice;
    this->LatticeData->Initialize();
    vtkPointDetailData::WriteLattice(this->Current, this->LatticeData);
    this->Mapping->SetInputData(this->DetailData);
    this->BaseMapping->SetInputData(this->DetailData);
    this->Mapping->Update();
  }
  this->UpdateEditedModel();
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
  this->Unsaved = false;
  this->Edited = nullptr;
  this->SetPatch(nullptr, nullptr, nullptr);
  this->History.Clear();
}

void EditorDocument::KeepEdits()
{
  // the model the next patch is cut from is the edited one: edits made on earlier patches stay,
  // and stay undoable (the state goes into the history)
  this->History.ForgetRedo(); // its lattice edits were of this patch
  if (this->PatchEdited() && this->Edited)
  {
    this->RecordState();
    auto working = vtkSmartPointer<vtkPolyData>::New();
    working->DeepCopy(this->Edited);
    this->Loaded = working;
    this->Selection->SetInputData(this->Loaded);
  }
}

bool EditorDocument::SelectPatch(
  const std::array<double, 3>& seed, double radius, std::string& error)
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
  return this->TakeSelection("selecting the patch", error);
}

bool EditorDocument::TakeSelection(const std::string& stage, std::string& error)
{
  if (!this->Run(this->Selection, stage, error))
  {
    this->SetPatch(nullptr, nullptr, nullptr);
    return false;
  }
  auto patch = vtkSmartPointer<vtkPolyData>::New();
  patch->ShallowCopy(this->Selection->GetOutput()); // the selection's output is made anew next time
  this->SetPatch(patch, nullptr, nullptr);
  return true;
}

bool EditorDocument::SelectPainted(const std::vector<char>& painted, std::string& error)
{
  if (!this->Loaded ||
    painted.size() != static_cast<std::size_t>(this->Loaded->GetNumberOfPoints()))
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
  return this->TakeSelection("selecting the painted patch", error);
}

vtkPolyData* EditorDocument::Patch() const
{
  return this->PatchData;
}

bool EditorDocument::BuildBaseSurface(int levels, std::string& error)
{
  if (!this->PatchReady)
  {
    error = "select a patch first";
    return false;
  }
  SimplifyLargePatches(this->Parameterization, this->Patch()->GetNumberOfPoints());
  this->Fit->SetNumberOfLevels(levels);
  BSplineLattice lattice;
  if (!this->Run(this->Parameterization, "parameterizing", error) ||
    !this->Run(this->Fit, "fitting", error) ||
    !this->Run(this->Extraction, "extracting the detail", error) ||
    !vtkPointDetailData::ReadLattice(this->Fit->GetOutput(0), lattice, error))
  {
    return false;
  }
  this->History.ForgetRedo();
  if (this->PatchEdited())
  {
    this->RecordState(); // the edits of the previous base surface stay undoable
  }
  auto detail = vtkSmartPointer<vtkPolyData>::New();
  detail->ShallowCopy(this->Extraction->GetOutput());
  this->SetPatch(this->PatchData, detail, &lattice);
  return true;
}

vtkPolyData* EditorDocument::EditedPatch() const
{
  return this->Mapping->GetOutput();
}

vtkPolyData* EditorDocument::Detail() const
{
  return this->BaseReady ? this->DetailData.Get() : this->Extraction->GetOutput();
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
  vtkDataArray* order = this->PatchReady
    ? this->Patch()->GetPointData()->GetArray(vtkPointDetailArrays::BoundaryIndexName())
    : nullptr;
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
  if (!this->Edited || this->EditedFrom != this->Loaded)
  {
    this->EditedFrom = this->Loaded;
    this->Edited = vtkSmartPointer<vtkPolyData>::New();
    this->Edited->ShallowCopy(this->Loaded);
    vtkNew<vtkPoints> points; // its own, in double precision, written in place by every edit
    points->SetDataTypeToDouble();
    points->DeepCopy(this->Loaded->GetPoints());
    this->Edited->SetPoints(points);
  }
  vtkPolyData* patch = this->BaseReady ? this->EditedPatch() : nullptr;
  std::string error; // (the patch was cut from this model: its ids are the model's)
  if (patch)
  {
    io::WritePatchBack(patch, this->Edited->GetPoints(), error);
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

void EditorDocument::Record(const BSplineLattice& before)
{
  this->History.Record(before);
  this->Unsaved = true;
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
  BSplineLattice twisted;
  if (!this->Run(twist, "twisting", error) ||
    !vtkPointDetailData::ReadLattice(twist->GetOutput(), twisted, error))
  {
    return false;
  }
  const BSplineLattice before = this->Current;
  this->SetLattice(twisted);
  this->Record(before);
  return true;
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
  BSplineLattice sculpted;
  if (!this->Run(sculpt, "sculpting", error) ||
    !vtkPointDetailData::ReadLattice(sculpt->GetOutput(), sculpted, error))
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
  this->History.Undo([this](const Step& step) { return this->Apply(step); });
}

void EditorDocument::Redo()
{
  this->History.Redo([this](const Step& step) { return this->Apply(step); });
}

void EditorDocument::SetLattice(const BSplineLattice& lattice)
{
  this->Current = lattice;
  vtkPointDetailData::UpdateLatticePoints(lattice, this->LatticeData);
  this->Mapping->Update(); // incremental: only the points the changed control points carry
  this->UpdateEditedModel();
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
  BSplineLattice stretched;
  if (!this->Run(stretch, "stretching", error) ||
    !vtkPointDetailData::ReadLattice(stretch->GetOutput(), stretched, error))
  {
    return false;
  }
  this->SetLattice(stretched);
  return true;
}

vtkSmartPointer<vtkPolyData> EditorDocument::Parameterized(
  vtkPolyData* patch, const std::string& stage, std::string& error) const
{
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputData(patch);
  SimplifyLargePatches(parameterization, patch->GetNumberOfPoints());
  if (!this->Run(parameterization, stage, error))
  {
    return nullptr;
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(parameterization->GetOutput());
  return result;
}

void EditorDocument::ReplaceModel(
  vtkPolyData* model, vtkPolyData* patch, const BSplineLattice& lattice)
{
  this->RecordState();
  this->Loaded = model;
  this->Selection->SetInputData(this->Loaded);
  this->SetPatch(patch, patch, &lattice);
  this->Unsaved = true;
}

bool EditorDocument::Paste(const EditorDocument& source, const std::array<double, 3>& at,
  double degrees, double scale, std::string& error)
{
  if (!this->BaseReady)
  {
    error = "build the base surface of the patch to paste onto first";
    return false;
  }
  if (!source.HasPatch() || source.RimOrder.size() < 3)
  {
    error = "select the patch to paste first (on the source model)";
    return false;
  }
  vtkPolyData* host = this->EditedPatch();
  vtkPolyData* piece = source.BaseReady ? source.EditedPatch() : source.Patch();
  vtkSmartPointer<vtkPolyData> placed;
  try
  {
    placed = Placed(piece, source.RimOrder, this->PasteTarget(at), degrees, scale);
  }
  catch (const std::exception& e)
  {
    error = e.what();
    return false;
  }
  auto hostCopy = vtkSmartPointer<vtkPolyData>::New();
  hostCopy->DeepCopy(host); // the mapping's output changes with the next edit
  vtkNew<vtkPatchPaste> paste;
  paste->SetInputData(placed);
  paste->SetHostData(hostCopy);
  paste->SetLatticeData(this->LatticeData);
  if (!this->Run(paste, "pasting", error))
  {
    return false;
  }
  return this->TakePaste(paste->GetOutput(0), paste->GetOutput(1), error);
}

std::pair<Vector3, Vector3> EditorDocument::PasteTarget(const std::array<double, 3>& at) const
{
  // the edited surface at the host point nearest `at`, the base surface's normal turned to the
  // side of the host's
  vtkPolyData* host = this->EditedPatch();
  const vtkIdType spot = NearestPoint(host, at);
  vtkDataArray* uv = host->GetPointData()->GetArray(vtkPointDetailArrays::UVName());
  Vector3 normal =
    this->Current.Sample(uv->GetComponent(spot, 0), uv->GetComponent(spot, 1)).Normal();
  if (vtkDataArray* hostNormals = host->GetPointData()->GetNormals())
  {
    if (TupleOf(hostNormals, spot).dot(normal) < 0.0)
    {
      normal = -normal;
    }
  }
  return { PointOf(host, spot), normal };
}

bool EditorDocument::TakePaste(vtkPolyData* pastedPiece, vtkPolyData* hostRest, std::string& error)
{
  // the model: the covered host points leave, the pasted ones join; the patch: the rest of the
  // host (its rim the patch's rim) and the pasted piece, both over the current base surface
  vtkPolyData* host = this->EditedPatch();
  auto pasted = vtkSmartPointer<vtkPolyData>::New();
  pasted->DeepCopy(pastedPiece);
  auto rest = vtkSmartPointer<vtkPolyData>::New();
  rest->DeepCopy(hostRest);
  auto* restIds = vtkIdTypeArray::SafeDownCast(
    rest->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName()));
  auto* hostIds = vtkIdTypeArray::SafeDownCast(
    host->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName()));
  vtkDataArray* rimIndex =
    rest->GetPointData()->GetArray(vtkPointDetailArrays::BoundaryIndexName());
  if (!restIds || !hostIds || !rimIndex)
  {
    error = "the patch lost its OriginalIds or BoundaryIndex";
    return false;
  }
  std::vector<char> dropped(static_cast<std::size_t>(this->Edited->GetNumberOfPoints()), 0);
  for (vtkIdType i = 0; i < hostIds->GetNumberOfTuples(); ++i)
  {
    dropped[static_cast<std::size_t>(hostIds->GetValue(i))] = 1;
  }
  for (vtkIdType i = 0; i < restIds->GetNumberOfTuples(); ++i)
  {
    dropped[static_cast<std::size_t>(restIds->GetValue(i))] = 0;
  }
  pasted->GetPointData()->RemoveArray(vtkPointDetailArrays::OriginalIdsName());
  std::vector<vtkIdType> newIds;
  auto model = RecomposeModel(this->Edited, pasted, dropped, newIds);
  for (vtkIdType i = 0; i < restIds->GetNumberOfTuples(); ++i)
  {
    restIds->SetValue(i, newIds[static_cast<std::size_t>(restIds->GetValue(i))]);
  }
  vtkSmartPointer<vtkDataArray> pastedRim = vtk::TakeSmartPointer(rimIndex->NewInstance());
  pastedRim->SetName(vtkPointDetailArrays::BoundaryIndexName());
  pastedRim->SetNumberOfTuples(pasted->GetNumberOfPoints());
  pastedRim->Fill(-1);
  pasted->GetPointData()->RemoveArray(vtkPointDetailArrays::BoundaryIndexName());
  pasted->GetPointData()->AddArray(pastedRim);
  vtkNew<vtkAppendPolyData> append; // the arrays both have: UV, Detail, DetailNormal, ids, rim
  append->AddInputData(rest);
  append->AddInputData(pasted);
  append->Update();
  auto patch = vtkSmartPointer<vtkPolyData>::New();
  patch->ShallowCopy(append->GetOutput());
  const BSplineLattice lattice = this->Current;
  this->ReplaceModel(model, patch, lattice);
  return true;
}

bool EditorDocument::Transfer(const EditorDocument& source,
  const std::vector<std::array<double, 3>>& sourceFeatures,
  const std::vector<std::array<double, 3>>& targetFeatures, int levels, double belt,
  std::string& error)
{
  if (!this->PatchReady)
  {
    error = "select the target patch first";
    return false;
  }
  if (!source.HasPatch())
  {
    error = "select the source patch first (on the source model)";
    return false;
  }
  if (sourceFeatures.size() != targetFeatures.size())
  {
    error = "feature points come in pairs: " + std::to_string(sourceFeatures.size()) +
      " on the source, " + std::to_string(targetFeatures.size()) + " on the target";
    return false;
  }
  if (!(belt >= 0.0 && belt < 0.5))
  {
    error = "the belt is a width in the parameter domain, from 0 to 0.5";
    return false;
  }
  vtkPolyData* target = this->BaseReady ? this->EditedPatch() : this->Patch();
  auto sourceUV = this->Parameterized(source.BaseReady ? source.EditedPatch() : source.Patch(),
    "parameterizing the source patch", error);
  auto targetUV =
    sourceUV ? this->Parameterized(target, "parameterizing the target patch", error) : nullptr;
  if (!targetUV)
  {
    return false;
  }
  vtkNew<vtkGeometricDetailTransfer> transfer;
  transfer->SetInputData(sourceUV);
  transfer->SetTargetData(targetUV);
  transfer->SetNumberOfLevels(levels);
  if (!sourceFeatures.empty())
  {
    transfer->SetSourceFeaturesData(PointSet(sourceFeatures));
    transfer->SetTargetFeaturesData(PointSet(targetFeatures));
  }
  transfer->SetUseBelt(belt > 0.0);
  if (belt > 0.0)
  {
    transfer->SetEffectiveRegion(belt, 1 - belt, belt, 1 - belt);
    transfer->SetFilterRegion(0.02, 0.98, 0.02, 0.98);
  }
  BSplineLattice lattice;
  if (!this->Run(transfer, "transferring the detail", error) ||
    !vtkPointDetailData::ReadLattice(transfer->GetOutput(1), lattice, error))
  {
    return false;
  }
  // the transferred points take the target patch's place; they are the patch now, ready to edit
  // on the target's base surface, the source's rim their rim
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(transfer->GetOutput(0));
  if (vtkDataArray* rim =
        sourceUV->GetPointData()->GetArray(vtkPointDetailArrays::BoundaryIndexName()))
  {
    moved->GetPointData()->AddArray(rim);
  }
  std::vector<char> dropped(static_cast<std::size_t>(this->Edited->GetNumberOfPoints()), 0);
  vtkDataArray* ids = target->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName());
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfTuples(); ++i)
  {
    dropped[static_cast<std::size_t>(ids->GetTuple1(i))] = 1;
  }
  std::vector<vtkIdType> newIds;
  this->ReplaceModel(RecomposeModel(this->Edited, moved, dropped, newIds), moved, lattice);
  return true;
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
