#include "EditorWindow.h"

#include "TwoModelPanel.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolButton>
#include <QUrl>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkHandleWidget.h>
#include <vtkIdList.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPointHandleRepresentation3D.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>
#include <vtkWorldPointPicker.h>

#include <algorithm>
#include <cmath>

namespace pointdetail::editor
{

EditorWindow::EditorWindow(QWidget* parent)
  : QMainWindow(parent)
{
  this->setWindowTitle("PointDetail editor");
  this->setAcceptDrops(true);
  this->Widget = new QVTKOpenGLNativeWidget(this);
  this->Widget->setObjectName("view");
  this->Widget->setRenderWindow(this->Window);
  this->Window->AddRenderer(this->Target.Renderer());
  this->SourceView.Renderer()->SetBackground(0.94, 0.95, 0.97);
  this->setCentralWidget(this->Widget);

  this->PaintActor->SetMapper(this->PaintMapper);
  this->PaintActor->GetProperty()->SetRepresentationToPoints();
  this->PaintActor->GetProperty()->SetRenderPointsAsSpheres(true);
  this->PaintActor->GetProperty()->SetPointSize(6.0);
  this->PaintActor->GetProperty()->SetColor(0.2, 0.7, 0.3);
  this->PaintActor->VisibilityOff();
  this->PaintActor->PickableOff();
  this->Target.Renderer()->AddActor(this->PaintActor);

  // a click picks the seed while "Pick seed" is on (the camera does not turn then)
  this->ClickCallback->SetClientData(this);
  this->ClickCallback->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<EditorWindow*>(self)->OnLeftButton();
  });
  this->Window->GetInteractor()->AddObserver(
    vtkCommand::LeftButtonPressEvent, this->ClickCallback, 10.0);
  this->MoveCallback->SetClientData(this);
  this->MoveCallback->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<EditorWindow*>(self)->OnMouseMove();
  });
  this->Window->GetInteractor()->AddObserver(vtkCommand::MouseMoveEvent, this->MoveCallback, 10.0);
  this->ReleaseCallback->SetClientData(this);
  this->ReleaseCallback->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<EditorWindow*>(self)->OnLeftButtonUp();
  });
  this->Window->GetInteractor()->AddObserver(
    vtkCommand::LeftButtonReleaseEvent, this->ReleaseCallback, 10.0);
  this->HandleCallback->SetClientData(this);
  this->HandleCallback->SetCallback([](vtkObject* caller, unsigned long event, void* self, void*) {
    static_cast<EditorWindow*>(self)->OnHandleMoved(caller, event);
  });

  this->BuildPanel();
  this->BuildTwoModelPanel();
  this->BuildMenus();
  this->Status = new QLabel(this);
  this->statusBar()->addWidget(this->Status, 1);
  // long stages report here and can be cancelled; the window keeps answering meanwhile
  this->ProgressBar = new QProgressBar(this);
  this->ProgressBar->setObjectName("progress");
  this->ProgressBar->setRange(0, 100);
  this->ProgressBar->setMaximumWidth(220);
  this->ProgressBar->hide();
  this->statusBar()->addPermanentWidget(this->ProgressBar);
  this->Cancel = new QPushButton("Cancel", this);
  this->Cancel->setObjectName("cancel");
  this->Cancel->hide();
  this->statusBar()->addPermanentWidget(this->Cancel);
  connect(this->Cancel, &QPushButton::clicked, this, [this] { this->CancelRequested = true; });
  this->Doc.Progress = [this](const std::string& stage, double fraction) {
    return this->OnProgress(stage, fraction);
  };
  this->Source.Progress = this->Doc.Progress;
  this->UpdateStatus();
  this->resize(1000, 700);
}

EditorWindow::~EditorWindow()
{
  this->ClearHandles();
}

void EditorWindow::BuildPanel()
{
  auto* panel = new QWidget(this);
  auto* form = new QFormLayout(panel);
  this->PickSeed = new QToolButton(panel);
  this->PickSeed->setObjectName("pickSeed");
  this->PickSeed->setText("Pick seed");
  this->PickSeed->setCheckable(true);
  this->PickSeed->setToolTip("Click on the model to put the patch's centre there");
  form->addRow("Patch", this->PickSeed);
  this->Radius = new QDoubleSpinBox(panel);
  this->Radius->setObjectName("radius");
  this->Radius->setDecimals(4);
  this->Radius->setRange(0.0001, 1e6);
  this->Radius->setToolTip("Geodesic radius of the patch; the patch updates as it changes");
  form->addRow("Radius", this->Radius);
  this->PaintTool = new QToolButton(panel);
  this->PaintTool->setObjectName("paint");
  this->PaintTool->setText("Paint patch");
  this->PaintTool->setCheckable(true);
  this->PaintTool->setToolTip("Drag over the model to paint the patch with a brush");
  form->addRow("Or", this->PaintTool);
  this->Brush = new QDoubleSpinBox(panel);
  this->Brush->setObjectName("brush");
  this->Brush->setDecimals(3);
  this->Brush->setRange(0.001, 0.5);
  this->Brush->setValue(0.05);
  this->Brush->setSingleStep(0.01);
  this->Brush->setToolTip("Radius of the brush, as a fraction of the model's size");
  form->addRow("Brush", this->Brush);
  this->Levels = new QSpinBox(panel);
  this->Levels->setObjectName("levels");
  this->Levels->setRange(1, 8);
  this->Levels->setValue(4);
  this->Levels->setToolTip("Levels of the base surface: the detail is what is finer");
  form->addRow("Levels", this->Levels);
  this->Build = new QPushButton("Build base surface", panel);
  this->Build->setObjectName("build");
  form->addRow(this->Build);
  this->SurfaceHandleTool = new QToolButton(panel);
  this->SurfaceHandleTool->setObjectName("surfaceHandle");
  this->SurfaceHandleTool->setText("Add surface handle");
  this->SurfaceHandleTool->setCheckable(true);
  this->SurfaceHandleTool->setToolTip(
    "Click the patch: a handle there drags the surface exactly through "
    "it (direct FFD), the other surface handles pinned");
  form->addRow("FFD", this->SurfaceHandleTool);
  this->HandleLevel = new QSpinBox(panel);
  this->HandleLevel->setObjectName("handleLevel");
  this->HandleLevel->setRange(0, 8);
  this->HandleLevel->setValue(2);
  this->HandleLevel->setToolTip(
    "The hierarchy level of the handles: higher is coarser, for wide edits");
  form->addRow("Handle level", this->HandleLevel);
  this->SculptTool = new QToolButton(panel);
  this->SculptTool->setObjectName("sculpt");
  this->SculptTool->setText("Sculpt stroke");
  this->SculptTool->setCheckable(true);
  this->SculptTool->setToolTip("Drag across the model: the base surface bends along the stroke");
  form->addRow("Sculpt", this->SculptTool);
  this->Strength = new QDoubleSpinBox(panel);
  this->Strength->setObjectName("strength");
  this->Strength->setDecimals(4);
  this->Strength->setRange(-1.0, 1.0);
  this->Strength->setValue(0.03);
  this->Strength->setSingleStep(0.01);
  this->Strength->setToolTip(
    "How far the stroke pushes along the normal, as a fraction of the patch's size");
  form->addRow("Strength", this->Strength);
  this->Width = new QDoubleSpinBox(panel);
  this->Width->setObjectName("width");
  this->Width->setDecimals(3);
  this->Width->setRange(0.01, 1.0);
  this->Width->setValue(0.2);
  this->Width->setSingleStep(0.05);
  this->Width->setToolTip(
    "Width of the bent swath, as a fraction of the patch's size (chooses the level)");
  form->addRow("Width", this->Width);
  this->TwistAngle = new QDoubleSpinBox(panel);
  this->TwistAngle->setObjectName("twistAngle");
  this->TwistAngle->setRange(-360.0, 360.0);
  this->TwistAngle->setValue(30.0);
  this->TwistAngle->setSuffix(" deg");
  form->addRow("Twist angle", this->TwistAngle);
  this->StretchMode = new QCheckBox("Dragging a handle stretches", panel);
  this->StretchMode->setObjectName("stretch");
  this->StretchMode->setToolTip(
    "A dragged handle pulls the surface at its place, the region of the radius "
    "below following smoothly (vtkBaseSurfaceStretch), instead of moving its control point");
  form->addRow("Stretch", this->StretchMode);
  this->TwistRadius = new QDoubleSpinBox(panel);
  this->TwistRadius->setObjectName("twistRadius");
  this->TwistRadius->setDecimals(3);
  this->TwistRadius->setRange(0.01, 2.0);
  this->TwistRadius->setValue(0.3);
  this->TwistRadius->setToolTip(
    "Radius of the region that turns or stretches, as a fraction of the patch's size");
  form->addRow("Region radius", this->TwistRadius);
  this->TwistButton = new QPushButton("Twist at the last handle", panel);
  this->TwistButton->setObjectName("twist");
  this->TwistButton->setToolTip(
    "Turn the surface about its normal at the handle dragged last (or the middle)");
  form->addRow(this->TwistButton);
  connect(this->TwistButton, &QPushButton::clicked, this, [this] {
    if (!this->Doc.HasBaseSurface())
    {
      return;
    }
    const int level = std::min(this->HandleLevel->value(), this->Doc.HandleLevels() - 1);
    const auto positions = this->Doc.HandlePositions(level);
    const int k = this->LastHandle >= 0 && this->LastHandle < static_cast<int>(positions.size())
      ? this->LastHandle
      : static_cast<int>(positions.size() / 2);
    const double size = std::sqrt(this->Doc.Patch()->GetLength2());
    std::string error;
    if (!this->Doc.Twist(positions[static_cast<std::size_t>(k)], this->TwistAngle->value(),
          this->TwistRadius->value() * size, error))
    {
      this->statusBar()->showMessage(QString::fromStdString(error), 8000);
      return;
    }
    this->ShowHandles();
    this->Refresh();
  });
  this->Coloring = new QComboBox(panel);
  this->Coloring->setObjectName("coloring");
  this->Coloring->addItems({ "Edited", "Original", "Base surface", "Detail height t" });
  this->Coloring->setToolTip("What the patch shows: the edited points, the original ones, the base "
                             "surface alone, or the edited points coloured by their detail height");
  form->addRow("Show", this->Coloring);
  auto* dock = new QDockWidget("Tools", this);
  dock->setObjectName("tools");
  dock->setWidget(panel);
  this->addDockWidget(Qt::LeftDockWidgetArea, dock);

  // (the tools that take the mouse exclude each other: BuildTwoModelPanel, which has more)
  connect(this->Radius, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
    [this] { this->Reselect(); });
  connect(this->Build, &QPushButton::clicked, this, [this] { this->BuildBaseSurface(); });
  connect(this->HandleLevel, qOverload<int>(&QSpinBox::valueChanged), this,
    [this] { this->ShowHandles(); });
  connect(this->Coloring, qOverload<int>(&QComboBox::currentIndexChanged), this,
    [this] { this->Refresh(); });
}

void EditorWindow::BuildMenus()
{
  QMenu* file = this->menuBar()->addMenu("&File");
  QAction* open = file->addAction("&Open...", this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open a point set", QString(),
      "Point sets (*.ply *.obj *.off *.xyz *.vtp);;All files (*)");
    if (!path.isEmpty())
    {
      this->OpenFile(path);
    }
  });
  open->setShortcut(QKeySequence::Open);
  QAction* save = file->addAction("&Save as...", this, [this] {
    const QString path = QFileDialog::getSaveFileName(
      this, "Save the edited model", QString(), "PLY (*.ply);;VTP (*.vtp)");
    if (!path.isEmpty())
    {
      this->SaveTo(path);
    }
  });
  save->setShortcut(QKeySequence::Save);
  file->addAction("Open so&urce model...", this, [this] {
    const QString path =
      QFileDialog::getOpenFileName(this, "Open the source model of paste and transfer", QString(),
        "Point sets (*.ply *.obj *.off *.xyz *.vtp);;All files (*)");
    if (!path.isEmpty())
    {
      this->OpenSourceFile(path);
    }
  });
  file->addAction("Save screens&hot...", this, [this] {
    const QString path =
      QFileDialog::getSaveFileName(this, "Save a screenshot", QString(), "PNG (*.png)");
    if (!path.isEmpty())
    {
      this->Screenshot(path);
    }
  });
  file->addAction("&Quit", this, &QWidget::close)->setShortcut(QKeySequence::Quit);
  QMenu* edit = this->menuBar()->addMenu("&Edit");
  this->UndoAction = edit->addAction("&Undo", this, [this] {
    this->Doc.Undo();
    this->HandleLevel->setMaximum(
      std::max(0, this->Doc.HandleLevels() - 1)); // a restored base surface
    this->ShowHandles();
    this->Refresh();
  });
  this->UndoAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
  this->RedoAction = edit->addAction("&Redo", this, [this] {
    this->Doc.Redo();
    this->HandleLevel->setMaximum(std::max(0, this->Doc.HandleLevels() - 1));
    this->ShowHandles();
    this->Refresh();
  });
  this->RedoAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
  QMenu* view = this->menuBar()->addMenu("&View");
  view
    ->addAction("&Reset view", this,
      [this] {
        this->Target.Renderer()->ResetCamera();
        this->SourceView.Renderer()->ResetCamera();
        this->Window->Render();
      })
    ->setShortcut(QKeySequence(Qt::Key_R));
}

bool EditorWindow::OpenFile(const QString& path, bool quiet)
{
  if (!quiet && this->Doc.Modified() &&
    QMessageBox::question(this, "PointDetail editor",
      "The model has unsaved edits. Open another anyway?", QMessageBox::Open | QMessageBox::Cancel,
      QMessageBox::Cancel) != QMessageBox::Open)
  {
    return false;
  }
  std::string error;
  if (!this->Doc.Open(path.toStdString(), error))
  {
    this->Fail("Cannot open " + path, error, quiet);
    return false;
  }
  this->ClearHandles();
  this->HasSeed = false;
  const double diagonal = std::sqrt(this->Doc.Model()->GetLength2());
  {
    const QSignalBlocker block(this->Radius);
    this->Radius->setValue(0.2 * diagonal);
    this->Radius->setSingleStep(0.01 * diagonal);
  }
  this->setWindowTitle("PointDetail editor - " + QFileInfo(path).fileName());
  this->Refresh();
  this->Target.Renderer()->ResetCamera();
  this->Window->Render();
  return true;
}

bool EditorWindow::SaveTo(const QString& path, bool quiet)
{
  std::string error;
  if (!this->Doc.Save(path.toStdString(), error))
  {
    this->Fail("Cannot save " + path, error, quiet);
    return false;
  }
  this->statusBar()->showMessage("saved " + path, 5000);
  return true;
}

bool EditorWindow::Screenshot(const QString& path)
{
  this->Window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(this->Window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.toStdString().c_str());
  writer->Write();
  return QFileInfo(path).size() > 0;
}

vtkRenderer* EditorWindow::Renderer() const
{
  return this->Target.Renderer();
}

vtkRenderer* EditorWindow::SourceRenderer() const
{
  return this->SourceView.Renderer();
}

namespace
{
QPoint WidgetPixel(QWidget* widget, vtkRenderer* renderer, const std::array<double, 3>& world)
{
  renderer->SetWorldPoint(world[0], world[1], world[2], 1.0);
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  const double ratio = widget->devicePixelRatioF();
  return QPoint(static_cast<int>(std::lround(display[0] / ratio)),
    static_cast<int>(std::lround(widget->height() - display[1] / ratio)));
}
} // namespace

QPoint EditorWindow::ScreenPosition(const std::array<double, 3>& world) const
{
  return WidgetPixel(this->Widget, this->Target.Renderer(), world);
}

QPoint EditorWindow::SourceScreenPosition(const std::array<double, 3>& world) const
{
  return WidgetPixel(this->Widget, this->SourceView.Renderer(), world);
}

std::vector<QPoint> EditorWindow::SurfaceHandleScreenPositions() const
{
  std::vector<QPoint> screen;
  for (const auto& p : this->Doc.SurfaceHandlePositions())
  {
    screen.push_back(this->ScreenPosition(p));
  }
  return screen;
}

std::vector<QPoint> EditorWindow::HandleScreenPositions() const
{
  std::vector<QPoint> screen;
  for (const auto& handle : this->Handles)
  {
    double p[3];
    static_cast<vtkPointHandleRepresentation3D*>(handle->GetRepresentation())->GetWorldPosition(p);
    screen.push_back(this->ScreenPosition({ p[0], p[1], p[2] }));
  }
  return screen;
}

void EditorWindow::PaintAt(const std::array<double, 3>& center)
{
  vtkStaticPointLocator* locator = this->Target.Locator();
  vtkPolyData* drawn = this->Target.Drawn();
  const double radius = this->Brush->value() * drawn->GetLength();
  // dabs along the way from the last one, so that a fast stroke paints no dotted line
  const double gap = this->PaintedIds.empty()
    ? 0.0
    : std::hypot(
        center[0] - this->LastDab[0], center[1] - this->LastDab[1], center[2] - this->LastDab[2]);
  const int dabs = gap < 10.0 * radius ? 1 + static_cast<int>(2.0 * gap / radius) : 1;
  vtkNew<vtkIdList> brushed;
  for (int d = 1; d <= dabs; ++d)
  {
    const double t = static_cast<double>(d) / dabs;
    double at[3];
    for (int c = 0; c < 3; ++c)
    {
      at[c] = dabs == 1 ? center[c] : this->LastDab[c] + t * (center[c] - this->LastDab[c]);
    }
    locator->FindPointsWithinRadius(radius, at, brushed);
    for (vtkIdType k = 0; k < brushed->GetNumberOfIds(); ++k)
    {
      const vtkIdType i = brushed->GetId(k);
      if (!this->Painted[static_cast<std::size_t>(i)])
      {
        this->Painted[static_cast<std::size_t>(i)] = 1;
        this->PaintedIds.push_back(i);
      }
    }
  }
  this->LastDab = center;
  vtkNew<vtkPoints> shown;
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i : this->PaintedIds)
  {
    const vtkIdType id = shown->InsertNextPoint(drawn->GetPoint(i));
    verts->InsertNextCell(1, &id);
  }
  vtkNew<vtkPolyData> paint;
  paint->SetPoints(shown);
  paint->SetVerts(verts);
  this->PaintMapper->SetInputData(paint);
  this->PaintActor->VisibilityOn();
  this->Window->Render();
}

bool EditorWindow::PickOnModel(std::array<double, 3>& point) const
{
  const int* at = this->Window->GetInteractor()->GetEventPosition();
  return !this->OverSource() && this->Target.Pick(at[0], at[1], point);
}

bool EditorWindow::OverSource() const
{
  const int* at = this->Window->GetInteractor()->GetEventPosition();
  return this->Source.Model() && this->SourceView.Renderer()->IsInViewport(at[0], at[1]);
}

void EditorWindow::OnLeftButton()
{
  if (this->OnTwoModelClick())
  {
    this->ClickCallback->SetAbortFlag(1); // no camera turn for this click
    return;
  }
  if (this->SurfaceHandleTool->isChecked() && this->Doc.HasBaseSurface())
  {
    std::array<double, 3> p;
    std::string error;
    if (this->PickOnModel(p) && this->Doc.AddSurfaceHandle(p, error))
    {
      this->SurfaceHandleTool->setChecked(false);
      this->ShowHandles();
    }
    else if (!error.empty())
    {
      this->statusBar()->showMessage(QString::fromStdString(error), 8000);
    }
    this->ClickCallback->SetAbortFlag(1);
    return;
  }
  if (this->PaintTool->isChecked() && this->Doc.Model())
  {
    this->Painted.assign(static_cast<std::size_t>(this->Doc.Model()->GetNumberOfPoints()), 0);
    this->PaintedIds.clear();
    this->Painting = true;
    std::array<double, 3> p;
    if (this->PickOnModel(p))
    {
      this->PaintAt(p);
    }
    this->ClickCallback->SetAbortFlag(1);
    return;
  }
  if (this->SculptTool->isChecked() && this->Doc.HasBaseSurface())
  {
    this->Stroke.clear();
    std::array<double, 3> p;
    if (this->PickOnModel(p))
    {
      this->Stroke.push_back(p);
    }
    this->Stroking = true;
    this->ClickCallback->SetAbortFlag(1);
    return;
  }
  if (!this->PickSeed->isChecked() || !this->Doc.Model())
  {
    return;
  }
  if (this->PickOnModel(this->Seed))
  {
    this->HasSeed = true;
    this->PickSeed->setChecked(false); // one click, one seed: the next drags handles or turns
    this->Reselect();
  }
  this->ClickCallback->SetAbortFlag(1); // no camera turn for this click
}

void EditorWindow::OnMouseMove()
{
  if (this->Painting)
  {
    std::array<double, 3> p;
    if (this->PickOnModel(p))
    {
      this->PaintAt(p);
    }
    this->MoveCallback->SetAbortFlag(1);
    return;
  }
  if (!this->Stroking)
  {
    return;
  }
  std::array<double, 3> p;
  if (this->PickOnModel(p))
  {
    this->Stroke.push_back(p);
  }
  this->MoveCallback->SetAbortFlag(1);
}

void EditorWindow::OnLeftButtonUp()
{
  if (this->Painting)
  {
    this->Painting = false;
    this->ReleaseCallback->SetAbortFlag(1);
    this->PaintTool->setChecked(false);
    this->PaintActor->VisibilityOff();
    this->ClearHandles();
    std::string error;
    this->SetBusy(true);
    const bool ok = this->Doc.SelectPainted(this->Painted, error);
    this->SetBusy(false);
    if (!ok)
    {
      this->statusBar()->showMessage(QString::fromStdString(error), 8000);
    }
    this->Refresh();
    return;
  }
  if (!this->Stroking)
  {
    return;
  }
  this->Stroking = false;
  this->ReleaseCallback->SetAbortFlag(1);
  if (this->Stroke.size() < 2)
  {
    this->statusBar()->showMessage("a stroke needs a drag across the model", 5000);
    return;
  }
  const double size = std::sqrt(this->Doc.Patch()->GetLength2());
  std::string error;
  if (!this->Doc.Sculpt(
        this->Stroke, this->Strength->value() * size, this->Width->value() * size, error))
  {
    this->statusBar()->showMessage(QString::fromStdString(error), 8000);
    return;
  }
  this->ShowHandles();
  this->Refresh();
}

void EditorWindow::Reselect()
{
  if (!this->HasSeed)
  {
    return;
  }
  this->ClearHandles();
  std::string error;
  this->SetBusy(true);
  const bool ok = this->Doc.SelectPatch(this->Seed, this->Radius->value(), error);
  this->SetBusy(false);
  if (!ok)
  {
    this->statusBar()->showMessage(QString::fromStdString(error), 8000);
  }
  this->Refresh();
}

void EditorWindow::BuildBaseSurface()
{
  std::string error;
  this->ClearHandles();
  this->SetBusy(true);
  const bool ok = this->Doc.BuildBaseSurface(this->Levels->value(), error);
  this->SetBusy(false);
  if (!ok)
  {
    this->Fail("Cannot build the base surface", error, error == "cancelled");
    return;
  }
  this->HandleLevel->setMaximum(std::max(0, this->Doc.HandleLevels() - 1));
  this->ShowHandles();
  this->Refresh();
}

void EditorWindow::ClearHandles()
{
  for (auto* list : { &this->Handles, &this->SurfaceHandles })
  {
    for (auto& handle : *list)
    {
      handle->Off();
      handle->SetInteractor(nullptr);
    }
    list->clear();
  }
}

vtkSmartPointer<vtkHandleWidget> EditorWindow::MakeHandle(
  const std::array<double, 3>& at, double r, double g, double b, float priority)
{
  vtkNew<vtkPointHandleRepresentation3D> representation;
  representation->SetHandleSize(12);
  representation->AllOff();
  representation->SetWorldPosition(const_cast<double*>(at.data()));
  representation->GetProperty()->SetColor(r, g, b);
  representation->GetSelectedProperty()->SetColor(0.9, 0.1, 0.1);
  auto handle = vtkSmartPointer<vtkHandleWidget>::New();
  handle->SetPriority(priority); // where two handles overlap, the higher takes the drag
  handle->SetInteractor(this->Window->GetInteractor());
  handle->SetDefaultRenderer(this->Target.Renderer()); // not the source's, beside it
  handle->SetRepresentation(representation);
  handle->AddObserver(vtkCommand::StartInteractionEvent, this->HandleCallback);
  handle->AddObserver(vtkCommand::InteractionEvent, this->HandleCallback);
  handle->AddObserver(vtkCommand::EndInteractionEvent, this->HandleCallback);
  handle->On();
  return handle;
}

void EditorWindow::ShowHandles()
{
  this->ClearHandles();
  if (!this->Doc.HasBaseSurface())
  {
    return;
  }
  const int level = std::min(this->HandleLevel->value(), this->Doc.HandleLevels() - 1);
  for (const auto& p : this->Doc.HandlePositions(level))
  {
    this->Handles.push_back(this->MakeHandle(p, 0.1, 0.2, 0.8, 0.5f));
  }
  for (const auto& p : this->Doc.SurfaceHandlePositions())
  {
    this->SurfaceHandles.push_back(this->MakeHandle(p, 0.8, 0.1, 0.6, 0.6f));
  }
  this->Window->Render();
}

void EditorWindow::OnHandleMoved(vtkObject* caller, unsigned long event)
{
  auto indexIn = [caller](const std::vector<vtkSmartPointer<vtkHandleWidget>>& list) {
    const auto found = std::find_if(list.begin(), list.end(),
      [caller](const vtkSmartPointer<vtkHandleWidget>& h) { return h.GetPointer() == caller; });
    return found == list.end() ? -1 : static_cast<int>(found - list.begin());
  };
  const int k = indexIn(this->Handles);
  const int s = indexIn(this->SurfaceHandles);
  if (k < 0 && s < 0)
  {
    return;
  }
  const int level = std::min(this->HandleLevel->value(), this->Doc.HandleLevels() - 1);
  vtkHandleWidget* moved = k >= 0 ? this->Handles[static_cast<std::size_t>(k)]
                                  : this->SurfaceHandles[static_cast<std::size_t>(s)];
  double p[3];
  static_cast<vtkPointHandleRepresentation3D*>(moved->GetRepresentation())->GetWorldPosition(p);
  const bool stretching = k >= 0 && this->StretchMode->isChecked();
  if (event == vtkCommand::StartInteractionEvent)
  {
    this->Doc.BeginDrag();
    if (k >= 0)
    {
      this->LastHandle = k;
    }
    this->DragFrom = { p[0], p[1], p[2] };
    return;
  }
  if (stretching)
  {
    std::string error;
    const double radius = this->TwistRadius->value() * std::sqrt(this->Doc.Patch()->GetLength2());
    if (!this->Doc.DragStretch(this->DragFrom, { p[0], p[1], p[2] }, radius, error))
    {
      this->statusBar()->showMessage(QString::fromStdString(error), 5000);
    }
  }
  else if (k >= 0)
  {
    this->Doc.DragHandle(level, k, { p[0], p[1], p[2] });
  }
  else
  {
    this->Doc.DragSurfaceHandle(s, { p[0], p[1], p[2] });
  }
  // the other handles sit on the surface, which moved under some of them
  auto follow = [moved](const std::vector<vtkSmartPointer<vtkHandleWidget>>& list,
                  const std::vector<std::array<double, 3>>& positions) {
    for (std::size_t h = 0; h < list.size() && h < positions.size(); ++h)
    {
      if (list[h].GetPointer() != moved)
      {
        static_cast<vtkPointHandleRepresentation3D*>(list[h]->GetRepresentation())
          ->SetWorldPosition(const_cast<double*>(positions[h].data()));
      }
    }
  };
  follow(this->Handles, this->Doc.HandlePositions(level));
  follow(this->SurfaceHandles, this->Doc.SurfaceHandlePositions());
  if (event == vtkCommand::EndInteractionEvent)
  {
    this->Doc.EndDrag();
  }
  this->Refresh();
}

void EditorWindow::Refresh()
{
  const auto show = static_cast<ModelView::Show>(this->Coloring->currentIndex());
  this->Target.Update(this->Doc, show);
  this->Target.SetMarks(this->TargetPairs);
  this->SourceView.Update(this->Source, ModelView::Show::Edited);
  this->SourceView.SetMarks(this->SourcePairs);
  this->UndoAction->setEnabled(this->Doc.CanUndo());
  this->RedoAction->setEnabled(this->Doc.CanRedo());
  this->UpdateStatus();
  this->Window->Render();
}

void EditorWindow::UpdateStatus()
{
  vtkPolyData* model = this->Doc.Model();
  if (!model)
  {
    this->Status->setText("no model: File > Open, or drop a file here");
    return;
  }
  double b[6];
  model->GetBounds(b);
  QString text = QString("%1 points, bounds [%2, %3] x [%4, %5] x [%6, %7]")
                   .arg(model->GetNumberOfPoints())
                   .arg(b[0], 0, 'g', 4)
                   .arg(b[1], 0, 'g', 4)
                   .arg(b[2], 0, 'g', 4)
                   .arg(b[3], 0, 'g', 4)
                   .arg(b[4], 0, 'g', 4)
                   .arg(b[5], 0, 'g', 4);
  if (this->Doc.HasPatch())
  {
    text += QString("; patch %1 points").arg(this->Doc.Patch()->GetNumberOfPoints());
  }
  if (this->Doc.Modified())
  {
    text += " (edited)";
  }
  this->Status->setText(text);
}

bool EditorWindow::OnProgress(const std::string& stage, double fraction)
{
  this->ProgressBar->setFormat(QString::fromStdString(stage) + " %p%");
  this->ProgressBar->setValue(static_cast<int>(100.0 * fraction));
  QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  QApplication::processEvents(); // the Cancel button (the panel is disabled meanwhile)
  return !this->CancelRequested;
}

void EditorWindow::SetBusy(bool busy)
{
  this->CancelRequested = false;
  this->ProgressBar->setVisible(busy);
  this->Cancel->setVisible(busy);
  this->ProgressBar->setValue(0);
  for (const char* name : { "tools", "twoModels" })
  {
    if (auto* tools = this->findChild<QDockWidget*>(name))
    {
      tools->setEnabled(!busy);
    }
  }
  this->menuBar()->setEnabled(!busy);
  // nothing but Cancel takes input meanwhile: no handle drag, stroke or drop into a running stage
  this->Widget->setEnabled(!busy);
  this->setAcceptDrops(!busy);
  this->UndoAction->setEnabled(!busy && this->Doc.CanUndo());
  this->RedoAction->setEnabled(!busy && this->Doc.CanRedo());
}

void EditorWindow::Fail(const QString& what, const std::string& error, bool quiet)
{
  this->statusBar()->showMessage(what + ": " + QString::fromStdString(error), 10000);
  if (!quiet)
  {
    QMessageBox::warning(this, "PointDetail editor", what + ":\n" + QString::fromStdString(error));
  }
}

void EditorWindow::closeEvent(QCloseEvent* event)
{
  if (this->Doc.Modified() &&
    QMessageBox::question(this, "PointDetail editor", "The model has unsaved edits. Close anyway?",
      QMessageBox::Close | QMessageBox::Cancel, QMessageBox::Cancel) != QMessageBox::Close)
  {
    event->ignore();
    return;
  }
  event->accept();
}

void EditorWindow::dragEnterEvent(QDragEnterEvent* event)
{
  if (event->mimeData()->hasUrls())
  {
    event->acceptProposedAction();
  }
}

void EditorWindow::dropEvent(QDropEvent* event)
{
  const auto urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile())
  {
    this->OpenFile(urls.front().toLocalFile());
  }
}

} // namespace pointdetail::editor
