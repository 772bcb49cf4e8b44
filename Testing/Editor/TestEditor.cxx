// The editor driven through its widgets with QTest under Xvfb: open a real scan, pick a seed by
// clicking the model, build the base surface, drag a handle of the control net and check the
// points against the mapping filter on the same lattice, undo and redo with the keyboard,
// sculpt a stroke, twist, stretch, save and read back; with a second model, paste its patch and
// transfer its detail, undone exactly. A screenshot of each step goes to the test's folder.
#include "EditorWindow.h"
#include "OffscreenRendering.h"
#include "PointSetIO.h"
#include "XDisplay.h"
#include "vtkBaseSurfaceStretch.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkPointDetailData.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QImage>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QUrl>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

using pointdetail::editor::EditorWindow;

namespace
{
std::vector<std::array<double, 3>> PointsOf(vtkPolyData* data)
{
  std::vector<std::array<double, 3>> points(static_cast<std::size_t>(data->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    data->GetPoint(i, points[static_cast<std::size_t>(i)].data());
  }
  return points;
}

double LargestDifference(
  const std::vector<std::array<double, 3>>& a, const std::vector<std::array<double, 3>>& b)
{
  double largest = a.size() == b.size() ? 0.0 : 1e300;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    largest =
      std::max(largest, std::hypot(a[i][0] - b[i][0], a[i][1] - b[i][1], a[i][2] - b[i][2]));
  }
  return largest;
}

// the share of the screenshot's pixels that are not the white background
double Covered(const QString& path)
{
  const QImage image(path);
  if (image.isNull())
  {
    return 0.0;
  }
  long long drawn = 0;
  for (int y = 0; y < image.height(); ++y)
  {
    for (int x = 0; x < image.width(); ++x)
    {
      drawn += QColor(image.pixel(x, y)).lightness() < 245 ? 1 : 0;
    }
  }
  return static_cast<double>(drawn) / (image.width() * image.height());
}

// the model's point nearest to the camera: in front, so a click there lands on the model
std::array<double, 3> FrontPoint(vtkRenderer* renderer, vtkPolyData* cloud, double aboveY = -1e300)
{
  double eye[3];
  renderer->GetActiveCamera()->GetPosition(eye);
  std::array<double, 3> front{};
  double nearest = 1e300;
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    if (p[1] < aboveY)
    {
      continue;
    }
    const double d = std::hypot(p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]);
    if (d < nearest)
    {
      nearest = d;
      front = { p[0], p[1], p[2] };
    }
  }
  return front;
}

std::array<double, 3> FrontPoint(const EditorWindow& window)
{
  return FrontPoint(window.Renderer(), window.Document().Model());
}

void SendMove(QWidget* widget, const QPoint& at)
{
  QMouseEvent move(
    QEvent::MouseMove, at, widget->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(widget, &move);
}

// the points of the patch mapped again by the mapping filter onto the document's lattice
std::vector<std::array<double, 3>> MappedAgain(const EditorWindow& window)
{
  auto lattice = vtkSmartPointer<vtkPolyData>::New();
  vtkPointDetailData::WriteLattice(window.Document().Lattice(), lattice);
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputData(window.Document().Detail());
  mapping->SetLatticeData(lattice);
  mapping->Update();
  return PointsOf(mapping->GetOutput());
}

void Type(QDoubleSpinBox* box, double value)
{
  box->selectAll();
  QTest::keyClicks(box, QString::number(value));
  QTest::keyClick(box, Qt::Key_Return);
}

void Drag(QWidget* view, const QPoint& from, const QPoint& by, int steps)
{
  SendMove(view, from);
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, from);
  for (int step = 1; step <= steps; ++step)
  {
    SendMove(view, from + by * step / steps);
  }
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, from + by);
}

// opens spot, clicks a seed, builds the base surface
void OpenSpotPatch(EditorWindow& window, double radius)
{
  QApplication::setActiveWindow(&window); // for the keyboard shortcuts
  QVERIFY(window.OpenFile(
    QString::fromLocal8Bit(std::getenv("POINTDETAIL_SHARED_DATA_DIR")) + "/spot.obj", true));
  Type(window.findChild<QDoubleSpinBox*>("radius"), radius);
  QTest::mouseClick(window.findChild<QToolButton*>("pickSeed"), Qt::LeftButton);
  QTest::mouseClick(
    window.View(), Qt::LeftButton, Qt::NoModifier, window.ScreenPosition(FrontPoint(window)));
  QVERIFY(window.Document().HasPatch());
  QTest::mouseClick(window.findChild<QPushButton*>("build"), Qt::LeftButton);
  QVERIFY(window.Document().HasBaseSurface());
}

// opens nefertiti and selects a patch of more than 10,000 points at its front (a long base
// surface fit)
void OpenLargePatch(EditorWindow& window)
{
  QVERIFY(window.OpenFile(
    QString::fromLocal8Bit(std::getenv("POINTDETAIL_SHARED_DATA_DIR")) + "/nefertiti.obj", true));
  const double diagonal = std::sqrt(window.Document().Model()->GetLength2());
  Type(window.findChild<QDoubleSpinBox*>("radius"), 0.3 * diagonal);
  QTest::mouseClick(window.findChild<QToolButton*>("pickSeed"), Qt::LeftButton);
  QTest::mouseClick(
    window.View(), Qt::LeftButton, Qt::NoModifier, window.ScreenPosition(FrontPoint(window)));
  QVERIFY(window.Document().HasPatch());
  QVERIFY(window.Document().Patch()->GetNumberOfPoints() > 10000);
}

// Answers the next message box (a modal question) with `button` while it lives, keeping the
// question's text: closing a window with unsaved edits asks, and waits for the answer.
class MessageBoxAnswer
{
public:
  explicit MessageBoxAnswer(QMessageBox::StandardButton button)
  {
    QObject::connect(&this->Poll, &QTimer::timeout, [this, button] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
      {
        this->Question = box->text();
        this->Poll.stop();
        box->button(button)->click();
      }
    });
    this->Poll.start(10);
  }
  /// The question answered; empty when none was asked.
  const QString& Asked() const { return this->Question; }

private:
  QTimer Poll;
  QString Question;
};

// the share of pixels that differ clearly between two screenshots of the same size
double Changed(const QString& first, const QString& second)
{
  const QImage a(first);
  const QImage b(second);
  if (a.isNull() || a.size() != b.size())
  {
    return 0.0;
  }
  long long changed = 0;
  for (int y = 0; y < a.height(); ++y)
  {
    for (int x = 0; x < a.width(); ++x)
    {
      const QColor p(a.pixel(x, y));
      const QColor q(b.pixel(x, y));
      changed += std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) +
          std::abs(p.blue() - q.blue()) >
        90;
    }
  }
  return static_cast<double>(changed) / (a.width() * a.height());
}

} // namespace

class EditorTest : public QObject
{
  Q_OBJECT

private slots:
  void EditsAScanThroughItsWidgets();
  void BadFilesGiveAMessage();
  void ALongStageCanBeCancelled();
  void APatchCanBePainted();
  void AHandleStretchesTheSurface();
  void TheWindowAnswersDuringALongStage();
  void PastesAndTransfersFromASecondModel();
  void AsksBeforeClosingWithUnsavedEdits();
  void TheShowSelectorChoosesWhatThePatchShows();
  void TheCancelButtonStopsALongStage();
};

void EditorTest::EditsAScanThroughItsWidgets()
{
  const QString shots = QString::fromLocal8Bit(std::getenv("POINTDETAIL_SCREENSHOT_DIR"));
  const QString model =
    QString::fromLocal8Bit(std::getenv("POINTDETAIL_SHARED_DATA_DIR")) + "/spot.obj";
  EditorWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QApplication::setActiveWindow(&window);
  QVERIFY(window.OpenFile(model, true));
  const double diagonal = std::sqrt(window.Document().Model()->GetLength2());
  QVERIFY(window.Screenshot(shots + "/1-opened.png"));
  QVERIFY(Covered(shots + "/1-opened.png") > 0.02);

  // the patch: radius typed into its box, then "Pick seed" and a click on the model's front
  auto* radius = window.findChild<QDoubleSpinBox*>("radius");
  QVERIFY(radius);
  Type(radius, 0.4);
  QCOMPARE(radius->value(), 0.4);
  QTest::mouseClick(window.findChild<QToolButton*>("pickSeed"), Qt::LeftButton);
  const std::array<double, 3> target = FrontPoint(window);
  QTest::mouseClick(window.View(), Qt::LeftButton, Qt::NoModifier, window.ScreenPosition(target));
  QVERIFY2(window.Document().HasPatch(), "the click did not select a patch");
  QVERIFY(window.Document().Patch()->GetNumberOfPoints() > 100);
  QVERIFY(window.Screenshot(shots + "/2-patch.png"));

  // the base surface
  QTest::mouseClick(window.findChild<QPushButton*>("build"), Qt::LeftButton);
  QVERIFY(window.Document().HasBaseSurface());
  const auto original = PointsOf(window.Document().EditedPatch());
  QVERIFY(window.Screenshot(shots + "/3-base-surface.png"));

  // drag the handle nearest the middle of the view
  const auto handles = window.HandleScreenPositions();
  QVERIFY(!handles.empty());
  const QPoint middle(window.View()->width() / 2, window.View()->height() / 2);
  const QPoint grab =
    *std::min_element(handles.begin(), handles.end(), [&](const QPoint& a, const QPoint& b) {
      return (a - middle).manhattanLength() < (b - middle).manhattanLength();
    });
  Drag(window.View(), grab, QPoint(40, -30), 10);
  QVERIFY2(window.Document().CanUndo(), "the drag did not edit the lattice");
  const auto dragged = PointsOf(window.Document().EditedPatch());
  QVERIFY(LargestDifference(dragged, original) > 1e-3 * diagonal);
  // the points are where the mapping filter puts the detail on the same lattice
  QVERIFY(LargestDifference(MappedAgain(window), dragged) < 1e-9 * diagonal);
  // and the model the view draws has them in place of the patch's original points
  vtkPolyData* edited = window.Document().EditedModel();
  vtkDataArray* ids = window.Document().EditedPatch()->GetPointData()->GetArray("OriginalIds");
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
  {
    std::array<double, 3> p;
    edited->GetPoint(static_cast<vtkIdType>(ids->GetTuple1(i)), p.data());
    QVERIFY(LargestDifference({ p }, { dragged[static_cast<std::size_t>(i)] }) == 0.0);
  }
  QVERIFY(window.Screenshot(shots + "/4-dragged.png"));

  // undo and redo with the keyboard: back exactly, forward exactly
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(
    LargestDifference(PointsOf(window.Document().EditedPatch()), original) < 1e-12 * diagonal);
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedPatch()), dragged) < 1e-12 * diagonal);
  QVERIFY(window.Screenshot(shots + "/5-redone.png"));

  // a sculpting stroke across the patch, through the seed
  QTest::mouseClick(window.findChild<QToolButton*>("sculpt"), Qt::LeftButton);
  const QPoint from = window.ScreenPosition(target) - QPoint(40, 0);
  Drag(window.View(), from, QPoint(80, 0), 16);
  const auto sculpted = PointsOf(window.Document().EditedPatch());
  QVERIFY2(
    LargestDifference(sculpted, dragged) > 1e-3 * diagonal, "the stroke did not bend the surface");
  QVERIFY(LargestDifference(MappedAgain(window), sculpted) < 1e-9 * diagonal);
  QVERIFY(window.Screenshot(shots + "/6-sculpted.png"));
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedPatch()), dragged) < 1e-12 * diagonal);
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier); // the stroke again

  // a twist at the handle dragged last, by the angle typed into its box
  Type(window.findChild<QDoubleSpinBox*>("twistAngle"), 45);
  QTest::mouseClick(window.findChild<QPushButton*>("twist"), Qt::LeftButton);
  const auto twisted = PointsOf(window.Document().EditedPatch());
  QVERIFY2(
    LargestDifference(twisted, sculpted) > 1e-3 * diagonal, "the twist did not turn the surface");
  QVERIFY(window.Screenshot(shots + "/7-twisted.png"));
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(
    LargestDifference(PointsOf(window.Document().EditedPatch()), sculpted) < 1e-12 * diagonal);

  // a handle picked on the surface: dragging it moves the base surface exactly through it
  QTest::mouseClick(window.findChild<QToolButton*>("surfaceHandle"), Qt::LeftButton);
  QTest::mouseClick(window.View(), Qt::LeftButton, Qt::NoModifier, window.ScreenPosition(target));
  QCOMPARE(window.Document().SurfaceHandlePositions().size(), std::size_t(1));
  const QPoint on = window.SurfaceHandleScreenPositions().front();
  Drag(window.View(), on, QPoint(0, -30), 6);
  const auto pulled = PointsOf(window.Document().EditedPatch());
  QVERIFY2(LargestDifference(pulled, sculpted) > 1e-3 * diagonal,
    "the surface handle did not move the surface");
  // the surface point under the handle is where the mouse left it
  const QPoint landed = window.ScreenPosition(window.Document().SurfaceHandlePositions().front());
  QVERIFY2((landed - (on + QPoint(0, -30))).manhattanLength() <= 2,
    qPrintable(QString("the surface point is at (%1, %2), the handle was taken at (%3, %4)")
                 .arg(landed.x())
                 .arg(landed.y())
                 .arg(on.x())
                 .arg(on.y())));
  QVERIFY(LargestDifference(MappedAgain(window), pulled) < 1e-9 * diagonal);
  QVERIFY(window.Screenshot(shots + "/8-surface-handle.png"));
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(
    LargestDifference(PointsOf(window.Document().EditedPatch()), sculpted) < 1e-12 * diagonal);

  // save, read back
  QTemporaryDir folder;
  const QString saved = folder.path() + "/edited.vtp";
  QVERIFY(window.SaveTo(saved, true));
  QVERIFY(!window.Document().Modified());
  std::string error;
  auto back = pointdetail::io::ReadPointSet(saved.toStdString(), error);
  QVERIFY2(back, error.c_str());
  QVERIFY(LargestDifference(PointsOf(back), PointsOf(window.Document().EditedModel())) <
    1e-12 * diagonal);

  // a new patch (the radius changed) is cut from the edited model: the edits stay
  Type(radius, 0.3);
  QVERIFY(window.Document().HasPatch() && !window.Document().HasBaseSurface());
  QVERIFY(LargestDifference(PointsOf(back), PointsOf(window.Document().EditedModel())) <
    1e-12 * diagonal);
}

// a long stage (the base surface of a 20k-point patch of nefertiti) keeps the event loop served:
// a timer ticks while it runs, and the progress bar shows
void EditorTest::TheWindowAnswersDuringALongStage()
{
  EditorWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  OpenLargePatch(window);
  int ticks = 0;
  bool progressShown = false;
  QTimer timer;
  timer.setInterval(5);
  connect(&timer, &QTimer::timeout, [&] {
    ++ticks;
    progressShown = progressShown || window.findChild<QProgressBar*>("progress")->isVisible();
  });
  timer.start();
  QElapsedTimer clock;
  clock.start();
  QTest::mouseClick(window.findChild<QPushButton*>("build"), Qt::LeftButton); // returns when built
  const qint64 took = clock.elapsed();
  timer.stop();
  QVERIFY(window.Document().HasBaseSurface());
  QVERIFY2(ticks > 0 && progressShown,
    qPrintable(QString("during a %1 ms stage the timer ticked %2 times").arg(took).arg(ticks)));
}

void EditorTest::AHandleStretchesTheSurface()
{
  const QString shots = QString::fromLocal8Bit(std::getenv("POINTDETAIL_SCREENSHOT_DIR"));
  EditorWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  OpenSpotPatch(window, 0.4);
  const double diagonal = std::sqrt(window.Document().Model()->GetLength2());
  const auto before = PointsOf(window.Document().EditedPatch());
  const pointdetail::BSplineLattice start = window.Document().Lattice();
  auto* level = window.findChild<QSpinBox*>("handleLevel");
  const int shown = std::min(level->value(), window.Document().HandleLevels() - 1);
  const auto knots = window.Document().HandlePositions(shown);
  const auto handles = window.HandleScreenPositions();
  const QPoint middle(window.View()->width() / 2, window.View()->height() / 2);
  const std::size_t k = static_cast<std::size_t>(std::min_element(handles.begin(), handles.end(),
                                                   [&](const QPoint& a, const QPoint& b) {
                                                     return (a - middle).manhattanLength() <
                                                       (b - middle).manhattanLength();
                                                   }) -
    handles.begin());
  QTest::mouseClick(window.findChild<QCheckBox*>("stretch"), Qt::LeftButton);
  QVERIFY(window.findChild<QCheckBox*>("stretch")->isChecked());
  Drag(window.View(), handles[k], QPoint(30, -20), 10);
  const auto stretched = PointsOf(window.Document().EditedPatch());
  QVERIFY2(LargestDifference(stretched, before) > 1e-3 * diagonal,
    "the handle did not stretch the surface");
  QVERIFY(LargestDifference(MappedAgain(window), stretched) < 1e-9 * diagonal);
  // the surface at the handle went where the mouse left it
  const auto after = window.Document().HandlePositions(shown);
  const QPoint landed = window.ScreenPosition(after[k]);
  QVERIFY2((landed - (handles[k] + QPoint(30, -20))).manhattanLength() <= 2,
    qPrintable(
      QString("the surface at the handle is drawn at (%1, %2)").arg(landed.x()).arg(landed.y())));
  // and the lattice is the stretch filter's for that move, from where the drag began
  auto lattice = vtkSmartPointer<vtkPolyData>::New();
  vtkPointDetailData::WriteLattice(start, lattice);
  vtkNew<vtkBaseSurfaceStretch> stretch;
  stretch->SetInputData(lattice);
  stretch->SetHandlePoint(knots[k].data());
  stretch->SetMove(after[k][0] - knots[k][0], after[k][1] - knots[k][1], after[k][2] - knots[k][2]);
  stretch->SetRadius(window.findChild<QDoubleSpinBox*>("twistRadius")->value() *
    std::sqrt(window.Document().Patch()->GetLength2()));
  stretch->Update();
  pointdetail::BSplineLattice expected;
  std::string error;
  QVERIFY(vtkPointDetailData::ReadLattice(stretch->GetOutput(), expected, error));
  double largest = 0.0;
  for (std::size_t c = 0; c < expected.Points().size(); ++c)
  {
    largest =
      std::max(largest, (expected.Points()[c] - window.Document().Lattice().Points()[c]).norm());
  }
  QVERIFY2(
    largest < 1e-6 * diagonal, qPrintable(QString("the lattice differs by %1").arg(largest)));
  QVERIFY(window.Screenshot(shots + "/8b-stretched.png"));
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedPatch()), before) < 1e-12 * diagonal);
}

void EditorTest::PastesAndTransfersFromASecondModel()
{
  const QString shots = QString::fromLocal8Bit(std::getenv("POINTDETAIL_SCREENSHOT_DIR"));
  const QString data = QString::fromLocal8Bit(std::getenv("POINTDETAIL_SHARED_DATA_DIR"));
  EditorWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  OpenSpotPatch(window, 0.4);
  const double diagonal = std::sqrt(window.Document().Model()->GetLength2());
  window.findChild<QDockWidget*>("twoModels")->raise(); // its tab
  QVERIFY(window.OpenSourceFile(data + "/homer.obj", true));
  QVERIFY(window.Document().HasBaseSurface()); // the edited model is as it was

  // the source patch: its radius typed, a click on the source model on the right
  Type(window.findChild<QDoubleSpinBox*>("sourceRadius"), 0.12);
  QTest::mouseClick(window.findChild<QToolButton*>("pickSourceSeed"), Qt::LeftButton);
  double sourceBox[6];
  window.SourceDocument().Model()->GetBounds(sourceBox);
  const auto sourceFront =
    FrontPoint(window.SourceRenderer(), window.SourceDocument().Model(), // the face
      sourceBox[3] - 0.2 * (sourceBox[3] - sourceBox[2]));
  QTest::mouseClick(
    window.View(), Qt::LeftButton, Qt::NoModifier, window.SourceScreenPosition(sourceFront));
  QVERIFY2(window.SourceDocument().HasPatch(), qPrintable(window.statusBar()->currentMessage()));
  const vtkIdType pieceSize = window.SourceDocument().Patch()->GetNumberOfPoints();
  QVERIFY(pieceSize > 50);
  QVERIFY(window.Screenshot(shots + "/10-two-models.png"));

  // cut and paste: a click on the edited patch puts the source patch there
  const auto beforePaste = PointsOf(window.Document().EditedModel());
  const vtkIdType patchBefore = window.Document().EditedPatch()->GetNumberOfPoints();
  const auto beforePatch = PointsOf(window.Document().EditedPatch());
  const auto at = FrontPoint(window);
  QTest::mouseClick(window.findChild<QToolButton*>("pasteTool"), Qt::LeftButton);
  QTest::mouseClick(window.View(), Qt::LeftButton, Qt::NoModifier, window.ScreenPosition(at));
  vtkPolyData* patch = window.Document().EditedPatch();
  const vtkIdType covered = patchBefore + pieceSize - patch->GetNumberOfPoints();
  QVERIFY2(covered > 0 && covered < patchBefore,
    qPrintable(QString("%1 host points covered; %2")
                 .arg(covered)
                 .arg(window.statusBar()->currentMessage())));
  QCOMPARE(window.Document().EditedModel()->GetNumberOfPoints(),
    vtkIdType(beforePaste.size()) + pieceSize - covered);
  QVERIFY(LargestDifference(MappedAgain(window), PointsOf(patch)) < 1e-9 * diagonal);
  // the pasted points lie around where the click was
  double nearest = 1e300;
  for (vtkIdType i = patch->GetNumberOfPoints() - pieceSize; i < patch->GetNumberOfPoints(); ++i)
  {
    double p[3];
    patch->GetPoint(i, p);
    nearest = std::min(nearest, std::hypot(p[0] - at[0], p[1] - at[1], p[2] - at[2]));
  }
  QVERIFY2(nearest < 0.05 * diagonal,
    qPrintable(QString("the pasted patch is %1 from the click").arg(nearest)));
  QVERIFY(window.Screenshot(shots + "/11-pasted.png"));
  // it rides on the base surface: a handle dragged moves it as the mapping does
  const auto pasted = PointsOf(patch);
  const auto handles = window.HandleScreenPositions();
  Drag(window.View(), handles[handles.size() / 2], QPoint(25, -25), 8);
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedPatch()), pasted) > 1e-3 * diagonal);
  QVERIFY(LargestDifference(MappedAgain(window), PointsOf(window.Document().EditedPatch())) <
    1e-9 * diagonal);
  // undone: the drag, then the paste, exactly
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedPatch()), pasted) < 1e-12 * diagonal);
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedModel()), beforePaste) == 0.0);
  QCOMPARE(window.Document().EditedPatch()->GetNumberOfPoints(), patchBefore);

  // transfer with one feature pair: the source seed onto the target's front point
  QTest::mouseClick(window.findChild<QToolButton*>("featureTool"), Qt::LeftButton);
  QTest::mouseClick(
    window.View(), Qt::LeftButton, Qt::NoModifier, window.SourceScreenPosition(sourceFront));
  QTest::mouseClick(window.View(), Qt::LeftButton, Qt::NoModifier, window.ScreenPosition(at));
  QCOMPARE(window.SourceFeatures().size(), std::size_t(1));
  QCOMPARE(window.TargetFeatures().size(), std::size_t(1));
  QTest::mouseClick(window.findChild<QToolButton*>("featureTool"), Qt::LeftButton); // off
  QTest::mouseClick(window.findChild<QPushButton*>("transfer"), Qt::LeftButton);
  QVERIFY2(window.Document().HasBaseSurface(), qPrintable(window.statusBar()->currentMessage()));
  vtkPolyData* moved = window.Document().EditedPatch();
  QCOMPARE(moved->GetNumberOfPoints(), pieceSize);
  QCOMPARE(window.Document().EditedModel()->GetNumberOfPoints(),
    vtkIdType(beforePaste.size()) - patchBefore + pieceSize);
  QVERIFY(moved->GetPointData()->GetArray("BlendWeight"));
  // the transferred points stand on a base surface where the target patch was (within its box,
  // a tenth wider), and are ready to edit on it
  double box[6];
  vtkNew<vtkPoints> targetPoints;
  for (const auto& p : beforePatch)
  {
    targetPoints->InsertNextPoint(p.data());
  }
  targetPoints->GetBounds(box);
  double movedBox[6];
  window.Document().BaseSurface()->GetBounds(movedBox);
  for (int c = 0; c < 3; ++c)
  {
    const double margin = 0.1 * (box[2 * c + 1] - box[2 * c]);
    QVERIFY2(movedBox[2 * c] > box[2 * c] - margin && movedBox[2 * c + 1] < box[2 * c + 1] + margin,
      qPrintable(
        QString("along %1 the transferred points' base spans [%2, %3], the target patch [%4, %5]")
          .arg(c)
          .arg(movedBox[2 * c])
          .arg(movedBox[2 * c + 1])
          .arg(box[2 * c])
          .arg(box[2 * c + 1])));
  }
  QVERIFY(moved->GetPointData()->GetArray("OriginalIds"));
  QVERIFY(LargestDifference(MappedAgain(window), PointsOf(moved)) < 1e-9 * diagonal);
  QVERIFY(window.Screenshot(shots + "/12-transferred.png"));
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedModel()), beforePaste) == 0.0);
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  QCOMPARE(window.Document().EditedPatch()->GetNumberOfPoints(), pieceSize);
}

void EditorTest::BadFilesGiveAMessage()
{
  EditorWindow window;
  // a file dropped on the window opens
  const QString model =
    QString::fromLocal8Bit(std::getenv("POINTDETAIL_SHARED_DATA_DIR")) + "/spot.obj";
  QMimeData data;
  data.setUrls({ QUrl::fromLocalFile(model) });
  QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &enter);
  QVERIFY(enter.isAccepted());
  QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &drop);
  QVERIFY(window.Document().Model() && window.Document().Model()->GetNumberOfPoints() > 0);
  QCOMPARE(QString::fromStdString(window.Document().Path()), model);
  QVERIFY(!window.OpenFile("/nonexistent/model.ply", true));
  QCOMPARE(QString::fromStdString(window.Document().Path()), model); // the model stays
  QVERIFY(!window.SaveTo("/nonexistent/folder/out.ply", true));
}

void EditorTest::APatchCanBePainted()
{
  const QString shots = QString::fromLocal8Bit(std::getenv("POINTDETAIL_SCREENSHOT_DIR"));
  EditorWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QVERIFY(window.OpenFile(
    QString::fromLocal8Bit(std::getenv("POINTDETAIL_SHARED_DATA_DIR")) + "/spot.obj", true));
  auto* brush = window.findChild<QDoubleSpinBox*>("brush");
  brush->selectAll();
  QTest::keyClicks(brush, "0.04");
  QTest::keyClick(brush, Qt::Key_Return);
  QTest::mouseClick(window.findChild<QToolButton*>("paint"), Qt::LeftButton);
  // a brush stroke over the model's front (its point nearest to the camera)
  const QPoint middle = window.ScreenPosition(FrontPoint(window));
  QTest::mousePress(window.View(), Qt::LeftButton, Qt::NoModifier, middle - QPoint(20, 0));
  for (int step = 1; step <= 8; ++step)
  {
    SendMove(window.View(), middle + QPoint(-20 + 5 * step, 0));
  }
  QTest::mouseRelease(window.View(), Qt::LeftButton, Qt::NoModifier, middle + QPoint(20, 0));
  QVERIFY2(window.Document().HasPatch(),
    qPrintable("painting did not select a patch: " + window.statusBar()->currentMessage()));
  const vtkIdType n = window.Document().Patch()->GetNumberOfPoints();
  QVERIFY(n > 20);
  QVERIFY(n < window.Document().Model()->GetNumberOfPoints() / 2);
  QVERIFY(window.Screenshot(shots + "/9-painted.png"));
  // and it is a patch to edit like any other
  QTest::mouseClick(window.findChild<QPushButton*>("build"), Qt::LeftButton);
  QVERIFY(window.Document().HasBaseSurface());
}

void EditorTest::ALongStageCanBeCancelled()
{
  pointdetail::editor::EditorDocument document;
  std::string error;
  const std::string model = std::string(std::getenv("POINTDETAIL_SHARED_DATA_DIR")) + "/spot.obj";
  QVERIFY2(document.Open(model, error), error.c_str());
  QVERIFY2(document.SelectPatch({ 0, 0, 0 }, 0.4, error), error.c_str());
  int reports = 0;
  document.Progress = [&](const std::string&, double) {
    return ++reports < 2;
  }; // cancel at the second
  QVERIFY(!document.BuildBaseSurface(4, error));
  QCOMPARE(QString::fromStdString(error), QString("cancelled"));
  QVERIFY(!document.HasBaseSurface());
  document.Progress = nullptr;
  QVERIFY2(document.BuildBaseSurface(4, error), error.c_str()); // and runs again afterwards
}

// closing (or opening another model) with unsaved edits asks first; Cancel keeps the window and
// its edits, Close closes; with nothing unsaved nothing is asked
void EditorTest::AsksBeforeClosingWithUnsavedEdits()
{
  EditorWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  OpenSpotPatch(window, 0.3);
  QVERIFY(!window.Document().Modified()); // a base surface is not an edit
  Type(window.findChild<QDoubleSpinBox*>("twistAngle"), 30);
  QTest::mouseClick(window.findChild<QPushButton*>("twist"), Qt::LeftButton);
  QVERIFY(window.Document().Modified());
  const auto twisted = PointsOf(window.Document().EditedModel());
  {
    const MessageBoxAnswer cancel(QMessageBox::Cancel);
    QVERIFY2(!window.close(), "the window closed with unsaved edits");
    QVERIFY2(cancel.Asked().contains("unsaved edits"), qPrintable(cancel.Asked()));
  }
  QVERIFY(window.isVisible());
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedModel()), twisted) == 0.0);
  {
    const MessageBoxAnswer cancel(QMessageBox::Cancel);
    const QString other =
      QString::fromLocal8Bit(std::getenv("POINTDETAIL_SHARED_DATA_DIR")) + "/homer.obj";
    QVERIFY2(!window.OpenFile(other), "another model replaced unsaved edits");
    QVERIFY2(cancel.Asked().contains("unsaved edits"), qPrintable(cancel.Asked()));
  }
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedModel()), twisted) == 0.0);
  {
    const MessageBoxAnswer close(QMessageBox::Close);
    QVERIFY(window.close());
    QVERIFY(close.Asked().contains("unsaved edits"));
  }
  QVERIFY(!window.isVisible());

  // saved: closing asks nothing (an answer of Cancel, were a question asked, would keep it open)
  window.show();
  QTemporaryDir folder;
  QVERIFY(window.SaveTo(folder.path() + "/twisted.vtp", true));
  const MessageBoxAnswer cancel(QMessageBox::Cancel);
  QVERIFY(window.close());
  QVERIFY2(cancel.Asked().isEmpty(), qPrintable(cancel.Asked()));
}

// the Show selector: the edited points, the original ones, the base surface, or the edited
// points coloured by their detail height
void EditorTest::TheShowSelectorChoosesWhatThePatchShows()
{
  const QString shots = QString::fromLocal8Bit(std::getenv("POINTDETAIL_SCREENSHOT_DIR"));
  EditorWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  OpenSpotPatch(window, 0.4);
  Type(window.findChild<QDoubleSpinBox*>("twistAngle"), 40);
  QTest::mouseClick(window.findChild<QPushButton*>("twist"), Qt::LeftButton);
  const pointdetail::editor::EditorDocument& document = window.Document();
  const pointdetail::editor::ModelView& view = window.TargetView();
  auto* show = window.findChild<QComboBox*>("coloring");
  QVERIFY(show && show->count() == 4);

  show->setCurrentIndex(1); // original
  QCOMPARE(view.Drawn(), document.Model());
  QCOMPARE(view.DrawnPatch(), document.Patch());
  QVERIFY(!view.ColoursByDetailHeight());
  show->setCurrentIndex(2); // base surface
  QCOMPARE(view.Drawn(), document.EditedModel());
  QCOMPARE(view.DrawnPatch(), document.BaseSurface());
  QVERIFY(!view.ColoursByDetailHeight());
  show->setCurrentIndex(0); // edited
  QCOMPARE(view.DrawnPatch(), document.EditedPatch());
  QVERIFY(!view.ColoursByDetailHeight());
  QVERIFY(window.Screenshot(shots + "/13-show-edited.png"));
  show->setCurrentIndex(3); // detail height
  QCOMPARE(view.DrawnPatch(), document.EditedPatch());
  QVERIFY(view.ColoursByDetailHeight());
  QVERIFY(window.Screenshot(shots + "/14-show-detail-height.png"));
  // and the colours are on the screen, in place of the patch's own colour
  const double changed =
    Changed(shots + "/13-show-edited.png", shots + "/14-show-detail-height.png");
  QVERIFY2(changed > 0.005,
    qPrintable(QString("coloured by detail height, %1 of the pixels changed").arg(changed)));
}

// the status bar's Cancel button, clicked during the base surface of a 20k-point patch, stops
// it: no base surface, the panel usable again, and the stage runs to its end when asked again
void EditorTest::TheCancelButtonStopsALongStage()
{
  EditorWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  OpenLargePatch(window);
  auto* cancel = window.findChild<QPushButton*>("cancel");
  QVERIFY(cancel && !cancel->isVisible());
  bool clicked = false;
  QTimer timer;
  connect(&timer, &QTimer::timeout, [&] {
    if (!clicked && cancel->isVisible())
    {
      clicked = true;
      QTest::mouseClick(cancel, Qt::LeftButton);
    }
  });
  timer.start(5);
  QTest::mouseClick(window.findChild<QPushButton*>("build"), Qt::LeftButton);
  timer.stop();
  QVERIFY2(clicked, "the Cancel button never showed during the stage");
  QVERIFY(!window.Document().HasBaseSurface());
  QVERIFY2(window.statusBar()->currentMessage().contains("cancelled"),
    qPrintable(window.statusBar()->currentMessage()));
  QVERIFY(!cancel->isVisible());
  QVERIFY(window.findChild<QDockWidget*>("tools")->isEnabled());
  QTest::mouseClick(window.findChild<QPushButton*>("build"), Qt::LeftButton);
  QVERIFY(window.Document().HasBaseSurface());
}

int main(int argc, char* argv[])
{
  std::string error;
  if (!pointdetail::render::EnsureDisplay(error))
  {
    std::cerr << error << "\n";
    return 1;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  EditorTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "TestEditor.moc"
