#include "TwoModelPanel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QToolButton>

namespace pointdetail::editor
{

namespace
{
QToolButton* Tool(QWidget* parent, const char* name, const char* text, const char* tip)
{
  auto* button = new QToolButton(parent);
  button->setObjectName(name);
  button->setText(text);
  button->setCheckable(true);
  button->setToolTip(tip);
  return button;
}

QDoubleSpinBox* Number(QWidget* parent, const char* name, double low, double high, double value,
  int decimals, const char* tip)
{
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName(name);
  box->setDecimals(decimals);
  box->setRange(low, high);
  box->setValue(value);
  box->setToolTip(tip);
  return box;
}
} // namespace

TwoModelPanel::TwoModelPanel(QWidget* parent)
  : QWidget(parent)
{
  auto* form = new QFormLayout(this);
  this->OpenSource = new QPushButton("Open source model...", this);
  this->OpenSource->setObjectName("openSource");
  this->OpenSource->setToolTip("A second model, drawn beside the edited one: the patch to paste or "
                               "whose detail to transfer comes from it");
  form->addRow(this->OpenSource);
  this->PickSourceSeed = Tool(
    this, "pickSourceSeed", "Pick source seed", "Click on the source model: its patch's centre");
  form->addRow("Source patch", this->PickSourceSeed);
  this->SourceRadius =
    Number(this, "sourceRadius", 0.0001, 1e6, 0.1, 4, "Geodesic radius of the source patch");
  form->addRow("Source radius", this->SourceRadius);
  this->PasteTool = Tool(this, "pasteTool", "Paste at...",
    "Click on the edited patch: the source patch is pasted there and rides on the base surface");
  form->addRow("Cut and paste", this->PasteTool);
  this->PasteAngle =
    Number(this, "pasteAngle", -360.0, 360.0, 0.0, 1, "Turn of the pasted patch about the normal");
  this->PasteAngle->setSuffix(" deg");
  form->addRow("Paste angle", this->PasteAngle);
  this->PasteScale = Number(this, "pasteScale", 0.01, 100.0, 1.0, 3, "Size of the pasted patch");
  form->addRow("Paste scale", this->PasteScale);
  this->FeatureTool = Tool(this, "featureTool", "Pick feature pairs",
    "Click a point on the source model, then where it must land on the edited model; again for "
    "more pairs");
  form->addRow("Features", this->FeatureTool);
  this->FeatureCount = new QLabel("no pairs", this);
  this->FeatureCount->setObjectName("featureCount");
  this->ClearFeatures = new QPushButton("Clear pairs", this);
  this->ClearFeatures->setObjectName("clearFeatures");
  form->addRow(this->FeatureCount, this->ClearFeatures);
  this->TransferLevels = new QSpinBox(this);
  this->TransferLevels->setObjectName("transferLevels");
  this->TransferLevels->setRange(1, 8);
  this->TransferLevels->setValue(3);
  this->TransferLevels->setToolTip(
    "Levels of both base surfaces: the detail that moves is what is finer");
  form->addRow("Transfer levels", this->TransferLevels);
  this->Belt = Number(this, "belt", 0.0, 0.45, 0.15, 3,
    "Width of the blending belt in the parameter domain (0: none), where the transferred detail "
    "fades into the target's own");
  form->addRow("Belt", this->Belt);
  this->TransferButton = new QPushButton("Transfer detail", this);
  this->TransferButton->setObjectName("transfer");
  this->TransferButton->setToolTip("The source patch's detail replaces the edited patch's");
  form->addRow(this->TransferButton);
}

} // namespace pointdetail::editor
