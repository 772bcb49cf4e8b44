// PointDetail editor: the document, without any GUI. It holds the model, the patch being
// edited and the detail pipeline on it (the same filters as everywhere: selection,
// parameterization, base surface, extraction, mapping, paste, transfer), the current lattice,
// and the undo and redo history: lattice edits, and whole states where the model itself changed
// (another patch, a paste, a transfer), so that every edit is undone exactly.
#pragma once

#include "BSplineLattice.h"
#include "EditHistory.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

class vtkAlgorithm;
class vtkPolyDataAlgorithm;
class vtkPointPatchSelection;
class vtkMeshlessParameterization;
class vtkMultilevelBSplineSurface;
class vtkGeometricDetailExtraction;
class vtkGeometricDetailMapping;

namespace pointdetail::editor
{

class EditorDocument
{
public:
  EditorDocument();
  ~EditorDocument();

  /// Called during long stages with the fraction done; returning false cancels the stage,
  /// which then fails with "cancelled".
  std::function<bool(const std::string& stage, double fraction)> Progress;

  /// Reads a model (PLY, OBJ, OFF, XYZ, VTP, or a scan: LAS, E57, PCD, PTS, PTX, CSV...; every
  /// field of the file rides to Save); normals are estimated by the selection later.
  bool Open(const std::string& path, std::string& error);
  /// Takes a model already in memory (as Open does after reading), named `path`.
  void SetModel(vtkPolyData* model, const std::string& path);
  vtkPolyData* Model() const { return this->Loaded; }
  const std::string& Path() const { return this->FilePath; }

  /// Cuts the patch: a geodesic disk of `radius` around the model point nearest `seed`. Edits of
  /// the previous patch stay in the model (they can no longer be undone then).
  bool SelectPatch(const std::array<double, 3>& seed, double radius, std::string& error);
  /// Cuts the patch from painted points instead (`painted`: one flag per model point).
  bool SelectPainted(const std::vector<char>& painted, std::string& error);
  vtkPolyData* Patch() const;
  bool HasPatch() const { return this->PatchReady; }

  /// Parameterizes the patch, fits a base surface of `levels` levels and extracts the detail.
  bool BuildBaseSurface(int levels, std::string& error);
  bool HasBaseSurface() const { return this->BaseReady; }
  const BSplineLattice& Lattice() const { return this->Current; }

  /// The patch with its detail on the current lattice (the mapping's output).
  vtkPolyData* EditedPatch() const;
  /// The model with the patch's points where the current lattice puts them (kept up to date
  /// by every edit: the patch's points are written into a copy of the model made once).
  vtkPolyData* EditedModel() const;
  /// The detail (extraction's output: UV, Detail, DetailNormal).
  vtkPolyData* Detail() const;
  /// The patch's points on the current base surface, without their detail.
  vtkPolyData* BaseSurface() const;
  /// The patch's boundary loop (a closed polyline through the edited patch's points).
  vtkSmartPointer<vtkPolyData> Boundary() const;

  /// The handles of a hierarchy level (0: the base lattice's control points; each level up
  /// halves them), where they sit on the base surface: one over each knot of that level's
  /// lattice, row by row (u fastest).
  int HandleLevels() const;
  std::vector<std::array<double, 3>> HandlePositions(int level) const;
  std::array<int, 2> HandleCount(int level) const;

  /// Live drag of handle k of `level` to `position`, from where it was when the drag began.
  /// EndDrag records the edit for undo.
  void BeginDrag();
  void DragHandle(int level, int k, const std::array<double, 3>& position);
  void EndDrag();

  /// Bends the base surface along a stroke drawn on the model (points in order), by `strength`
  /// along the normal over a swath `width` wide (vtkBaseSurfaceSculpt); one undoable edit.
  bool Sculpt(const std::vector<std::array<double, 3>>& stroke, double strength, double width,
    std::string& error);

  /// Twists the base surface by `degrees` about its normal at the handle point `at`, over a
  /// region of `radius` (vtkBaseSurfaceTwist, hierarchical); one undoable edit.
  bool Twist(const std::array<double, 3>& at, double degrees, double radius, std::string& error);

  /// Stretches the base surface at the handle point `from` (vtkBaseSurfaceStretch): the surface
  /// there moves to `to`, the region of `radius` around it following; live while dragging
  /// (between BeginDrag and EndDrag, each call from where the drag began).
  bool DragStretch(const std::array<double, 3>& from, const std::array<double, 3>& to,
    double radius, std::string& error);

  /// Cut and paste: the patch of `source` (another document, or this one) is moved so that its
  /// rim's plane lies on the tangent plane of the edited surface at `at` (a model point), turned
  /// by `degrees` about the normal there and scaled by `scale`, and pasted (vtkPatchPaste): the
  /// host points it covers leave the model, its points join the patch and ride on every later
  /// edit of the base surface with their own detail. One undoable edit.
  bool Paste(const EditorDocument& source, const std::array<double, 3>& at, double degrees,
    double scale, std::string& error);

  /// Detail transfer (vtkGeometricDetailTransfer): the detail of the patch of `source` replaces
  /// this patch's, over base surfaces of `levels` levels, with a C1 belt of `belt` (a width in
  /// the parameter domain; 0: none) and optional feature pairs (source points, target points,
  /// paired in order). The transferred points take the patch's place in the model, and the
  /// target's base surface is ready to edit them. One undoable edit.
  bool Transfer(const EditorDocument& source,
    const std::vector<std::array<double, 3>>& sourceFeatures,
    const std::vector<std::array<double, 3>>& targetFeatures, int levels, double belt,
    std::string& error);

  /// Handles picked on the surface (direct FFD): a handle at the patch point nearest to
  /// `near`, at that point's parameter. Dragging one moves the base surface exactly through its
  /// new place by the minimum change of the lattice, the other surface handles pinned.
  bool AddSurfaceHandle(const std::array<double, 3>& near, std::string& error);
  std::vector<std::array<double, 3>> SurfaceHandlePositions() const;
  void DragSurfaceHandle(int k, const std::array<double, 3>& position);
  void ClearSurfaceHandles() { this->SurfaceHandles.clear(); }

  bool CanUndo() const { return this->History.CanUndo(); }
  bool CanRedo() const { return this->History.CanRedo(); }
  void Undo();
  void Redo();
  bool Modified() const { return this->Unsaved; }

  /// Writes the edited model (temporary file, then renamed).
  bool Save(const std::string& path, std::string& error);

private:
  /// What an edit that is not a lattice edit changes; the data sets in it are never modified
  /// in place, so a state shares them with the document.
  struct State;
  using Step = std::variant<BSplineLattice, std::shared_ptr<const State>>;
  std::shared_ptr<const State> Capture() const;
  void Restore(const State& state);
  /// Applies `step`, returning the step that reverses it.
  Step Apply(const Step& step);
  /// Before the model or the patch changes: the state goes into the history, so that the edits
  /// made so far stay undoable.
  void RecordState();
  bool PatchEdited() const;
  bool TakeSelection(const std::string& stage, std::string& error);
  /// Starts editing `patch` (with its detail when `detail`, on `lattice`).
  void SetPatch(vtkPolyData* patch, vtkPolyData* detail, const BSplineLattice* lattice);
  void SetLattice(const BSplineLattice& lattice);
  void Record(const BSplineLattice& before);
  void KeepEdits();
  void OrderRim();
  bool Run(vtkAlgorithm* algorithm, const std::string& stage, std::string& error) const;
  /// Runs an edit of the lattice (its input set) and takes its output as the current lattice;
  /// with `record`, one undoable edit.
  bool TakeEdit(
    vtkPolyDataAlgorithm* edit, const std::string& stage, bool record, std::string& error);
  /// Where a paste at `at` lands: the host point nearest it and the surface's normal there.
  std::pair<Vector3, Vector3> PasteTarget(const std::array<double, 3>& at) const;
  /// The paste's outputs (the placed piece over the base surface, the host points it left) made
  /// the patch, in a model without the covered points; one undoable edit.
  bool TakePaste(vtkPolyData* pastedPiece, vtkPolyData* hostRest, std::string& error);
  /// After a paste or a transfer: the new model, and its patch (with its detail) on `lattice`;
  /// one undoable edit.
  void ReplaceModel(vtkPolyData* model, vtkPolyData* patch, const BSplineLattice& lattice);
  /// The patch parameterized (UV), as a copy.
  vtkSmartPointer<vtkPolyData> Parameterized(
    vtkPolyData* patch, const std::string& stage, std::string& error) const;

  vtkSmartPointer<vtkPolyData> Loaded;
  std::string FilePath;
  vtkNew<vtkPointPatchSelection> Selection;
  vtkNew<vtkMeshlessParameterization> Parameterization;
  vtkNew<vtkMultilevelBSplineSurface> Fit;
  vtkNew<vtkGeometricDetailExtraction> Extraction;
  vtkNew<vtkGeometricDetailMapping> Mapping;
  vtkNew<vtkGeometricDetailMapping> BaseMapping; // the same with no detail
  vtkSmartPointer<vtkPolyData>
    PatchData; // the patch (selection's output, or after a paste or transfer)
  vtkSmartPointer<vtkPolyData> DetailData;   // the patch with UV and Detail: the mapping's input
  vtkSmartPointer<vtkPolyData> LatticeData;  // the mapping's lattice input
  vtkSmartPointer<vtkPolyData> Edited;       // the model with the edited patch
  vtkSmartPointer<vtkPolyData> EditedFrom;   // the model Edited was made from
  vtkSmartPointer<vtkPolyData> StretchStart; // the lattice where a stretch drag began
  void UpdateEditedModel();
  BSplineLattice Current;
  BSplineLattice DragStart;
  std::vector<Vector2> SurfaceHandles; // their parameters
  std::vector<vtkIdType> RimOrder;     // the patch points of the boundary loop, in its order
  EditHistory<Step> History;
  bool PatchReady = false;
  bool BaseReady = false;
  bool Unsaved = false;
};

} // namespace pointdetail::editor
