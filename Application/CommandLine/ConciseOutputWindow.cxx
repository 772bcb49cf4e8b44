#include "ConciseOutputWindow.h"

#include <vtkObjectFactory.h>
#include <vtkSmartPointer.h>

#include <iostream>
#include <string>

namespace pointdetail::cli
{

vtkStandardNewMacro(ConciseOutputWindow);

namespace
{
// "ERROR: In file.cxx, line 12\nvtkClass (0x1234): message\n\n" -> "vtkClass: message"
std::string Concise(const char* text)
{
  std::string s = text ? text : "";
  const auto newline = s.find('\n');
  if (s.rfind("ERROR: In ", 0) == 0 || s.rfind("Warning: In ", 0) == 0)
  {
    s = newline == std::string::npos ? s : s.substr(newline + 1);
  }
  const auto open = s.find(" (0x");
  const auto close = s.find("): ");
  if (open != std::string::npos && close != std::string::npos && open < close)
  {
    s = s.substr(0, open) + s.substr(close + 1);
  }
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
  {
    s.pop_back();
  }
  return s;
}
} // namespace

void ConciseOutputWindow::DisplayErrorText(const char* text)
{
  std::cerr << "error: " << Concise(text) << "\n";
}

void ConciseOutputWindow::DisplayWarningText(const char* text)
{
  std::cerr << "warning: " << Concise(text) << "\n";
}

void ConciseOutputWindow::DisplayGenericWarningText(const char* text)
{
  std::cerr << "warning: " << Concise(text) << "\n";
}

void ConciseOutputWindow::Install()
{
  vtkOutputWindow::SetInstance(vtkSmartPointer<ConciseOutputWindow>::New());
}

} // namespace pointdetail::cli
