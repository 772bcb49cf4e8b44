// The editor driven through its widgets with QTest under Xvfb: open a real scan, pick a seed by
// clicking the model, build the base surface, drag a handle of the control net and check the
// points against the mapping filter on the same lattice, undo and redo with the keyboard,
// sculpt a stroke, save and read back. A screenshot of each step goes to the test's folder.
#include "EditorWindow.h"
#include "OffscreenRendering.h"
#include "PointSetIO.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkPointDetailData.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QImage>
#include <QMimeData>
#include <QUrl>
#include <QPushButton>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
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

double LargestDifference(const std::vector<std::array<double, 3>>& a, const std::vector<std::array<double, 3>>& b)
{
  double largest = a.size() == b.size() ? 0.0 : 1e300;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    largest = std::max(largest, std::hypot(a[i][0] - b[i][0], a[i][1] - b[i][1], a[i][2] - b[i][2]));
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
std::array<double, 3> FrontPoint(const EditorWindow& window)
{
  double eye[3];
  window.Renderer()->GetActiveCamera()->GetPosition(eye);
  vtkPolyData* cloud = window.Document().Model();
  std::array<double, 3> front{};
  double nearest = 1e300;
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    const double d = std::hypot(p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]);
    if (d < nearest)
    {
      nearest = d;
      front = { p[0], p[1], p[2] };
    }
  }
  return front;
}

void SendMove(QWidget* widget, const QPoint& at)
{
  QMouseEvent move(QEvent::MouseMove, at, widget->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(widget, &move);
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
};

void EditorTest::EditsAScanThroughItsWidgets()
{
  const QString shots = QString::fromLocal8Bit(std::getenv("POINTDETAIL_SCREENSHOT_DIR"));
  const QString model = QString::fromLocal8Bit(std::getenv("POINTDETAIL_SHARED_DATA_DIR")) + "/spot.obj";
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
  radius->selectAll();
  QTest::keyClicks(radius, QString::number(0.4));
  QTest::keyClick(radius, Qt::Key_Return);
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
  const QPoint grab = *std::min_element(handles.begin(), handles.end(), [&](const QPoint& a, const QPoint& b) {
    return (a - middle).manhattanLength() < (b - middle).manhattanLength();
  });
  SendMove(window.View(), grab);
  QTest::mousePress(window.View(), Qt::LeftButton, Qt::NoModifier, grab);
  for (int step = 1; step <= 10; ++step)
  {
    SendMove(window.View(), grab + QPoint(4 * step, -3 * step));
  }
  QTest::mouseRelease(window.View(), Qt::LeftButton, Qt::NoModifier, grab + QPoint(40, -30));
  QVERIFY2(window.Document().CanUndo(), "the drag did not edit the lattice");
  const auto dragged = PointsOf(window.Document().EditedPatch());
  QVERIFY(LargestDifference(dragged, original) > 1e-3 * diagonal);
  // the points are where the mapping filter puts the detail on the same lattice
  auto lattice = vtkSmartPointer<vtkPolyData>::New();
  vtkPointDetailData::WriteLattice(window.Document().Lattice(), lattice);
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputData(window.Document().Detail());
  mapping->SetLatticeData(lattice);
  mapping->Update();
  QVERIFY(LargestDifference(PointsOf(mapping->GetOutput()), dragged) < 1e-9 * diagonal);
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
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedPatch()), original) < 1e-12 * diagonal);
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedPatch()), dragged) < 1e-12 * diagonal);
  QVERIFY(window.Screenshot(shots + "/5-redone.png"));

  // a sculpting stroke across the patch, through the seed
  QTest::mouseClick(window.findChild<QToolButton*>("sculpt"), Qt::LeftButton);
  const QPoint from = window.ScreenPosition(target) - QPoint(40, 0);
  QTest::mousePress(window.View(), Qt::LeftButton, Qt::NoModifier, from);
  for (int step = 1; step <= 16; ++step)
  {
    SendMove(window.View(), from + QPoint(5 * step, 0));
  }
  QTest::mouseRelease(window.View(), Qt::LeftButton, Qt::NoModifier, from + QPoint(80, 0));
  const auto sculpted = PointsOf(window.Document().EditedPatch());
  QVERIFY2(LargestDifference(sculpted, dragged) > 1e-3 * diagonal, "the stroke did not bend the surface");
  vtkPointDetailData::WriteLattice(window.Document().Lattice(), lattice);
  mapping->SetLatticeData(lattice);
  mapping->Update();
  QVERIFY(LargestDifference(PointsOf(mapping->GetOutput()), sculpted) < 1e-9 * diagonal);
  QVERIFY(window.Screenshot(shots + "/6-sculpted.png"));
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedPatch()), dragged) < 1e-12 * diagonal);
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier); // the stroke again

  // a twist at the handle dragged last, by the angle typed into its box
  auto* angle = window.findChild<QDoubleSpinBox*>("twistAngle");
  angle->selectAll();
  QTest::keyClicks(angle, "45");
  QTest::keyClick(angle, Qt::Key_Return);
  QTest::mouseClick(window.findChild<QPushButton*>("twist"), Qt::LeftButton);
  const auto twisted = PointsOf(window.Document().EditedPatch());
  QVERIFY2(LargestDifference(twisted, sculpted) > 1e-3 * diagonal, "the twist did not turn the surface");
  QVERIFY(window.Screenshot(shots + "/7-twisted.png"));
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedPatch()), sculpted) < 1e-12 * diagonal);

  // a handle picked on the surface: dragging it moves the base surface exactly through it
  QTest::mouseClick(window.findChild<QToolButton*>("surfaceHandle"), Qt::LeftButton);
  QTest::mouseClick(window.View(), Qt::LeftButton, Qt::NoModifier, window.ScreenPosition(target));
  QCOMPARE(window.Document().SurfaceHandlePositions().size(), std::size_t(1));
  const QPoint on = window.SurfaceHandleScreenPositions().front();
  SendMove(window.View(), on);
  QTest::mousePress(window.View(), Qt::LeftButton, Qt::NoModifier, on);
  for (int step = 1; step <= 6; ++step)
  {
    SendMove(window.View(), on + QPoint(0, -5 * step));
  }
  QTest::mouseRelease(window.View(), Qt::LeftButton, Qt::NoModifier, on + QPoint(0, -30));
  const auto pulled = PointsOf(window.Document().EditedPatch());
  QVERIFY2(LargestDifference(pulled, sculpted) > 1e-3 * diagonal, "the surface handle did not move the surface");
  // the surface point under the handle is where the mouse left it
  const QPoint landed = window.ScreenPosition(window.Document().SurfaceHandlePositions().front());
  QVERIFY2((landed - (on + QPoint(0, -30))).manhattanLength() <= 2,
    qPrintable(QString("the surface point is at (%1, %2), the handle was taken at (%3, %4)").arg(landed.x()).arg(landed.y()).arg(on.x()).arg(on.y())));
  vtkPointDetailData::WriteLattice(window.Document().Lattice(), lattice);
  mapping->SetLatticeData(lattice);
  mapping->Update();
  QVERIFY(LargestDifference(PointsOf(mapping->GetOutput()), pulled) < 1e-9 * diagonal);
  QVERIFY(window.Screenshot(shots + "/8-surface-handle.png"));
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(LargestDifference(PointsOf(window.Document().EditedPatch()), sculpted) < 1e-12 * diagonal);

  // save, read back
  QTemporaryDir folder;
  const QString saved = folder.path() + "/edited.vtp";
  QVERIFY(window.SaveTo(saved, true));
  QVERIFY(!window.Document().Modified());
  std::string error;
  auto back = pointdetail::io::ReadPointSet(saved.toStdString(), error);
  QVERIFY2(back, error.c_str());
  QVERIFY(LargestDifference(PointsOf(back), PointsOf(window.Document().EditedModel())) < 1e-12 * diagonal);

  // a new patch (the radius changed) is cut from the edited model: the edits stay
  radius->selectAll();
  QTest::keyClicks(radius, QString::number(0.3));
  QTest::keyClick(radius, Qt::Key_Return);
  QVERIFY(window.Document().HasPatch() && !window.Document().HasBaseSurface());
  QVERIFY(LargestDifference(PointsOf(back), PointsOf(window.Document().EditedModel())) < 1e-12 * diagonal);
}

void EditorTest::BadFilesGiveAMessage()
{
  EditorWindow window;
  // a file dropped on the window opens
  const QString model = QString::fromLocal8Bit(std::getenv("POINTDETAIL_SHARED_DATA_DIR")) + "/spot.obj";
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
  QVERIFY(window.OpenFile(QString::fromLocal8Bit(std::getenv("POINTDETAIL_SHARED_DATA_DIR")) + "/spot.obj", true));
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
  QVERIFY2(window.Document().HasPatch(), qPrintable("painting did not select a patch: " + window.statusBar()->currentMessage()));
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
  document.Progress = [&](const std::string&, double) { return ++reports < 2; }; // cancel at the second
  QVERIFY(!document.BuildBaseSurface(4, error));
  QCOMPARE(QString::fromStdString(error), QString("cancelled"));
  QVERIFY(!document.HasBaseSurface());
  document.Progress = nullptr;
  QVERIFY2(document.BuildBaseSurface(4, error), error.c_str()); // and runs again afterwards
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
