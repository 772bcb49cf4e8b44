#include "TwoModelPanel.h"

#include "PanelControls.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QToolButton>

namespace pointdetail::editor
{

TwoModelPanel::TwoModelPanel(QWidget* parent)
  : QWidget(parent)
{
  auto* form = new QFormLayout(this);
  this->OpenSource = ButtonControl(this, "openSource", "Open source model...",
    "A second model, drawn beside the edited one: the patch to paste or whose detail to transfer "
    "comes from it");
  form->addRow(this->OpenSource);
  this->PickSourceSeed = ToolControl(
    this, "pickSourceSeed", "Pick source seed", "Click on the source model: its patch's centre");
  form->addRow("Source patch", this->PickSourceSeed);
  this->SourceRadius =
    NumberControl(this, "sourceRadius", 0.0001, 1e6, 0.1, 4, "Geodesic radius of the source patch");
  form->addRow("Source radius", this->SourceRadius);
  this->PasteTool = ToolControl(this, "pasteTool", "Paste at...",
    "Click on the edited patch: the source patch is pasted there and rides on the base surface");
  form->addRow("Cut and paste", this->PasteTool);
  this->PasteAngle = NumberControl(
    this, "pasteAngle", -360.0, 360.0, 0.0, 1, "Turn of the pasted patch about the normal");
  this->PasteAngle->setSuffix(" deg");
  form->addRow("Paste angle", this->PasteAngle);
  this->PasteScale =
    NumberControl(this, "pasteScale", 0.01, 100.0, 1.0, 3, "Size of the pasted patch");
  form->addRow("Paste scale", this->PasteScale);
  this->FeatureTool = ToolControl(this, "featureTool", "Pick feature pairs",
    "Click a point on the source model, then where it must land on the edited model; again for "
    "more pairs");
  form->addRow("Features", this->FeatureTool);
  this->FeatureCount = new QLabel("no pairs", this);
  this->FeatureCount->setObjectName("featureCount");
  this->ClearFeatures = ButtonControl(this, "clearFeatures", "Clear pairs");
  form->addRow(this->FeatureCount, this->ClearFeatures);
  this->TransferLevels = CountControl(this, "transferLevels", 1, 8, 3,
    "Levels of both base surfaces: the detail that moves is what is finer");
  form->addRow("Transfer levels", this->TransferLevels);
  this->Belt = NumberControl(this, "belt", 0.0, 0.45, 0.15, 3,
    "Width of the blending belt in the parameter domain (0: none), where the transferred detail "
    "fades into the target's own");
  form->addRow("Belt", this->Belt);
  this->TransferButton = ButtonControl(
    this, "transfer", "Transfer detail", "The source patch's detail replaces the edited patch's");
  form->addRow(this->TransferButton);
}

} // namespace pointdetail::editor
