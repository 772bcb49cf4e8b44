// PointDetail editor: one document drawn in one renderer: the model as shaded points, its patch
// (edited, original, base surface, or coloured by detail height) and boundary, and marks (the
// feature points clicked on it). Picks the model point under the mouse. The window draws the
// edited model in one and, when a second model is loaded, that one beside it.
#pragma once

#include <vtkNew.h>
#include <vtkStaticPointLocator.h>

#include <array>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;

namespace pointdetail::editor
{

class EditorDocument;

class ModelView
{
public:
  /// What the patch shows.
  enum class Show
  {
    Edited,
    Original,
    BaseSurface,
    DetailHeight
  };

  ModelView();
  ~ModelView();
  ModelView(const ModelView&) = delete;
  ModelView& operator=(const ModelView&) = delete;

  vtkRenderer* Renderer() const { return this->Scene; }
  /// Draws `document` (nothing when it has no model).
  void Update(const EditorDocument& document, Show show);
  /// Points drawn as marks (yellow), on top of the model.
  void SetMarks(const std::vector<std::array<double, 3>>& marks);
  /// The model as drawn (null before a model is shown).
  vtkPolyData* Drawn() const;
  /// The patch as drawn over it (null when there is none), and whether its points are coloured
  /// by their detail height.
  vtkPolyData* DrawnPatch() const;
  bool ColoursByDetailHeight() const;
  /// The model point drawn nearest to the visible surface at display pixel (x, y) (the depth
  /// buffer: a point behind the model's front is never picked); false on the background.
  bool Pick(int x, int y, std::array<double, 3>& point) const;
  /// A point locator over the model as drawn, built again only when its points change.
  vtkStaticPointLocator* Locator() const;

private:
  vtkNew<vtkRenderer> Scene;
  vtkNew<vtkActor> ModelActor;
  vtkNew<vtkPolyDataMapper> ModelMapper;
  vtkNew<vtkActor> PatchActor;
  vtkNew<vtkPolyDataMapper> PatchMapper;
  vtkNew<vtkActor> BoundaryActor;
  vtkNew<vtkPolyDataMapper> BoundaryMapper;
  vtkNew<vtkActor> MarkActor;
  vtkNew<vtkPolyDataMapper> MarkMapper;
  mutable vtkNew<vtkStaticPointLocator> PointLocator;
  mutable vtkPolyData* Located = nullptr;
  mutable unsigned long LocatedTime = 0;
};

} // namespace pointdetail::editor
