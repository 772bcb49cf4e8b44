// PointDetail editor: the tools that work between two loaded models, in their own dock: open
// a source model (drawn beside the edited one), pick its patch, paste that patch onto the edited
// surface, or transfer its detail onto the edited model's patch with feature pairs clicked on
// both and a blending belt. The window connects the controls to the document.
#pragma once

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QToolButton;

namespace pointdetail::editor
{

class TwoModelPanel : public QWidget
{
  Q_OBJECT

public:
  explicit TwoModelPanel(QWidget* parent = nullptr);

  QPushButton* OpenSource = nullptr;     // "Open source model..."
  QToolButton* PickSourceSeed = nullptr; // a click on the source picks its patch's centre
  QDoubleSpinBox* SourceRadius = nullptr;
  QToolButton* PasteTool = nullptr; // a click on the edited patch pastes the source patch there
  QDoubleSpinBox* PasteAngle = nullptr;
  QDoubleSpinBox* PasteScale = nullptr;
  QToolButton* FeatureTool = nullptr; // clicks alternate: a source point, then its target point
  QPushButton* ClearFeatures = nullptr;
  QLabel* FeatureCount = nullptr;
  QSpinBox* TransferLevels = nullptr;
  QDoubleSpinBox* Belt = nullptr;
  QPushButton* TransferButton = nullptr;
};

} // namespace pointdetail::editor
