// pointdetail-editor: edit a scan by hand, its detail kept.
#include "EditorWindow.h"

#include <QApplication>
#include <QStringList>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>

int main(int argc, char* argv[])
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  QApplication::setApplicationName("PointDetail editor");
  pointdetail::editor::EditorWindow window;
  const QStringList arguments = QApplication::arguments();
  if (arguments.size() > 1)
  {
    window.OpenFile(arguments.at(1));
  }
  window.show();
  return QApplication::exec();
}
