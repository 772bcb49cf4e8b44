// PointDetail command line: VTK's error and warning messages without the source file, line
// and object address, which mean nothing to someone running the tool.
#pragma once

#include <vtkOutputWindow.h>

namespace pointdetail::cli
{

class ConciseOutputWindow : public vtkOutputWindow
{
public:
  static ConciseOutputWindow* New();
  vtkTypeMacro(ConciseOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override;
  void DisplayWarningText(const char* text) override;
  void DisplayGenericWarningText(const char* text) override;

  /// Installs it as VTK's output window.
  static void Install();

protected:
  ConciseOutputWindow() = default;
};

} // namespace pointdetail::cli
