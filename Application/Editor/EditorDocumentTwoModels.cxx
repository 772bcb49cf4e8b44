// The editor's document: what works between two documents, cut and paste of a patch and detail
// transfer, each changing the model's points and one undoable edit.
#include "EditorDocument.h"

#include "DocumentPoints.h"
#include "ModelRecomposition.h"
#include "PastePlacement.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkGeometricDetailTransfer.h"
#include "vtkMeshlessParameterization.h"
#include "vtkPatchPaste.h"
#include "vtkPointDetailArrays.h"
#include "vtkPointDetailData.h"
#include "vtkPointPatchSelection.h"

#include <vtkAppendPolyData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace pointdetail::editor
{

using namespace document;

namespace
{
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

// `piece` (with its normals, if any, and its own arrays) moved by PlacePatch from its rim (the
// points `rim`) onto `target` (a point and its normal)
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
  vtkPointData* carried = piece->GetPointData();
  for (int a = 0; a < carried->GetNumberOfArrays(); ++a)
  {
    // the piece's own arrays (its colours, intensities, classes) ride with its points
    vtkAbstractArray* array = carried->GetAbstractArray(a);
    if (array && array->GetNumberOfTuples() == piece->GetNumberOfPoints() &&
      !vtkPointDetailArrays::IsStageArray(array->GetName()))
    {
      placed->GetPointData()->AddArray(array);
    }
  }
  if (normals)
  {
    placed->GetPointData()->SetNormals(placedNormals);
  }
  return placed;
}
} // namespace

vtkSmartPointer<vtkPolyData> EditorDocument::Parameterized(
  vtkPolyData* patch, const std::string& stage, std::string& error) const
{
  vtkNew<vtkMeshlessParameterization> parameterization;
  parameterization->SetInputData(patch);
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
  auto model = io::RecomposeModel(this->Edited, pasted, dropped, newIds);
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
  this->ReplaceModel(io::RecomposeModel(this->Edited, moved, dropped, newIds), moved, lattice);
  return true;
}

} // namespace pointdetail::editor
