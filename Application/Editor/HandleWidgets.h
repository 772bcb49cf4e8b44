// PointDetail editor: the VTK handle widgets the user drags: one over each knot of the shown
// lattice level (blue), and the handles picked on the surface for direct FFD (magenta, taking
// the drag where the two overlap). It reports their drags and puts them where the surface has
// moved them; what a drag does is the window's business.
#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <array>
#include <functional>
#include <vector>

class vtkCallbackCommand;
class vtkHandleWidget;
class vtkObject;
class vtkRenderWindowInteractor;
class vtkRenderer;

namespace pointdetail::editor
{

class HandleWidgets
{
public:
  using Position = std::array<double, 3>;
  enum class Kind
  {
    Lattice,
    Surface
  };
  enum class Phase
  {
    Begin,
    Move,
    End
  };

  /// The widgets go on `interactor`, drawn by `renderer` (of the edited model, not the source's).
  HandleWidgets(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer);
  ~HandleWidgets();
  HandleWidgets(const HandleWidgets&) = delete;
  HandleWidgets& operator=(const HandleWidgets&) = delete;

  /// Called as handle `index` of `kind` is dragged to `position`.
  std::function<void(Kind kind, int index, Phase phase, const Position& position)> Dragged;

  /// Replaces the handles by new ones at these places.
  void Show(const std::vector<Position>& lattice, const std::vector<Position>& surface);
  void Clear();
  /// Moves the handles to these places, but for the one being dragged.
  void Follow(const std::vector<Position>& lattice, const std::vector<Position>& surface);
  /// Where the lattice handles are now.
  std::vector<Position> LatticePositions() const;

private:
  using List = std::vector<vtkSmartPointer<vtkHandleWidget>>;
  vtkSmartPointer<vtkHandleWidget> Make(
    const Position& at, const std::array<double, 3>& color, float priority);
  void OnInteraction(vtkObject* caller, unsigned long event);

  vtkRenderWindowInteractor* Interactor;
  vtkRenderer* Renderer;
  vtkNew<vtkCallbackCommand> Callback;
  List Lattice;
  List Surface;
  vtkHandleWidget* Moving = nullptr;
};

} // namespace pointdetail::editor
