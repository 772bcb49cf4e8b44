#include "ToolPanel.h"

#include "PanelControls.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>

namespace pointdetail::editor
{

ToolPanel::ToolPanel(QWidget* parent)
  : QWidget(parent)
{
  auto* form = new QFormLayout(this);
  this->PickSeed = ToolControl(
    this, "pickSeed", "Pick seed", "Click on the model to put the patch's centre there");
  form->addRow("Patch", this->PickSeed);
  this->Radius = NumberControl(this, "radius", 0.0001, 1e6, 0.0001, 4,
    "Geodesic radius of the patch; the patch updates as it changes");
  form->addRow("Radius", this->Radius);
  this->PaintTool = ToolControl(
    this, "paint", "Paint patch", "Drag over the model to paint the patch with a brush");
  form->addRow("Or", this->PaintTool);
  this->Brush = NumberControl(
    this, "brush", 0.001, 0.5, 0.05, 3, "Radius of the brush, as a fraction of the model's size");
  this->Brush->setSingleStep(0.01);
  form->addRow("Brush", this->Brush);
  this->Levels = CountControl(
    this, "levels", 1, 8, 4, "Levels of the base surface: the detail is what is finer");
  form->addRow("Levels", this->Levels);
  this->Build = ButtonControl(this, "build", "Build base surface");
  form->addRow(this->Build);
  this->SurfaceHandleTool = ToolControl(this, "surfaceHandle", "Add surface handle",
    "Click the patch: a handle there drags the surface exactly through it (direct FFD), the other "
    "surface handles pinned");
  form->addRow("FFD", this->SurfaceHandleTool);
  this->HandleLevel = CountControl(this, "handleLevel", 0, 8, 2,
    "The hierarchy level of the handles: higher is coarser, for wide edits");
  form->addRow("Handle level", this->HandleLevel);
  this->SculptTool = ToolControl(this, "sculpt", "Sculpt stroke",
    "Drag across the model: the base surface bends along the stroke");
  form->addRow("Sculpt", this->SculptTool);
  this->Strength = NumberControl(this, "strength", -1.0, 1.0, 0.03, 4,
    "How far the stroke pushes along the normal, as a fraction of the patch's size");
  this->Strength->setSingleStep(0.01);
  form->addRow("Strength", this->Strength);
  this->Width = NumberControl(this, "width", 0.01, 1.0, 0.2, 3,
    "Width of the bent swath, as a fraction of the patch's size (chooses the level)");
  this->Width->setSingleStep(0.05);
  form->addRow("Width", this->Width);
  this->TwistAngle = NumberControl(this, "twistAngle", -360.0, 360.0, 30.0, 2,
    "How far the twist turns the surface about its normal");
  this->TwistAngle->setSuffix(" deg");
  form->addRow("Twist angle", this->TwistAngle);
  this->StretchMode = new QCheckBox("Dragging a handle stretches", this);
  this->StretchMode->setObjectName("stretch");
  this->StretchMode->setToolTip(
    "A dragged handle pulls the surface at its place, the region of the radius below following "
    "smoothly (vtkBaseSurfaceStretch), instead of moving its control point");
  form->addRow("Stretch", this->StretchMode);
  this->TwistRadius = NumberControl(this, "twistRadius", 0.01, 2.0, 0.3, 3,
    "Radius of the region that turns or stretches, as a fraction of the patch's size");
  form->addRow("Region radius", this->TwistRadius);
  this->TwistButton = ButtonControl(this, "twist", "Twist at the last handle",
    "Turn the surface about its normal at the handle dragged last (or the middle)");
  form->addRow(this->TwistButton);
  this->Coloring = new QComboBox(this);
  this->Coloring->setObjectName("coloring");
  this->Coloring->addItems({ "Edited", "Original", "Base surface", "Detail height t" });
  this->Coloring->setToolTip("What the patch shows: the edited points, the original ones, the base "
                             "surface alone, or the edited points coloured by their detail height");
  form->addRow("Show", this->Coloring);
}

} // namespace pointdetail::editor
