// PointDetail editor: the tools on the edited model, in their dock: the patch (a seed clicked on
// the model and a geodesic radius, or a painted region), the base surface's levels, the handles
// (the lattice level shown, handles picked on the surface), sculpting strokes, twist and
// stretch, and what the patch shows. The window connects the controls to the document.
#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QPushButton;
class QSpinBox;
class QToolButton;

namespace pointdetail::editor
{

class ToolPanel : public QWidget
{
  Q_OBJECT

public:
  explicit ToolPanel(QWidget* parent = nullptr);

  QToolButton* PickSeed = nullptr; // a click on the model puts the patch's centre there
  QDoubleSpinBox* Radius = nullptr;
  QToolButton* PaintTool = nullptr; // a drag over the model paints the patch
  QDoubleSpinBox* Brush = nullptr;  // a fraction of the model's size
  QSpinBox* Levels = nullptr;
  QPushButton* Build = nullptr;
  QToolButton* SurfaceHandleTool = nullptr; // a click on the patch adds a direct FFD handle
  QSpinBox* HandleLevel = nullptr;
  QToolButton* SculptTool = nullptr;  // a drag across the model bends the base surface
  QDoubleSpinBox* Strength = nullptr; // fractions of the patch's size
  QDoubleSpinBox* Width = nullptr;
  QDoubleSpinBox* TwistAngle = nullptr;  // degrees
  QCheckBox* StretchMode = nullptr;      // a dragged lattice handle stretches instead
  QDoubleSpinBox* TwistRadius = nullptr; // of twist and stretch, a fraction of the patch's size
  QPushButton* TwistButton = nullptr;
  QComboBox* Coloring = nullptr; // a ModelView::Show
};

} // namespace pointdetail::editor
