// PointDetail application support: what VTK's objects say (errors and warnings) caught while a
// capture lives, instead of going to VTK's output window, to be reported as our own message.
// The one capture of the application: the point set files, the offscreen rendering, the editor's
// document and the tests use it.
#pragma once

#include <vtkCallbackCommand.h>
#include <vtkSmartPointer.h>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

class vtkAlgorithm;
class vtkObject;

namespace pointdetail::io
{

class VtkMessageCapture
{
public:
  /// Catches what `objects` say from now until the capture ends.
  VtkMessageCapture(std::initializer_list<vtkObject*> objects);
  /// Catches what `algorithm` and its executive say (the executive reports a failed request).
  explicit VtkMessageCapture(vtkAlgorithm* algorithm);
  ~VtkMessageCapture();
  VtkMessageCapture(const VtkMessageCapture&) = delete;
  VtkMessageCapture& operator=(const VtkMessageCapture&) = delete;

  /// The error messages, without VTK's "ERROR: In file, line N" prefix, joined by "; ".
  const std::string& Errors() const { return this->Messages.Errors; }
  const std::string& Warnings() const { return this->Messages.Warnings; }
  /// An executive said a request failed (its message, a dump of the request, is not kept).
  bool RequestFailed() const { return this->Messages.RequestFailed; }

  /// A request failed, or `algorithm` said an error or set its error code. Warnings alone do not
  /// fail (vtkPLYReader warns "Could not open PLY file" and then fails its request), but they
  /// explain a failure.
  bool Failed(vtkAlgorithm* algorithm) const;
  /// The errors, else the warnings, else `fallback`.
  std::string Describe(const std::string& fallback) const;

  /// The command that collects, for observers set another way (an XML reader's parser errors).
  vtkCommand* Command() const { return this->Callback; }

  struct Collected
  {
    std::string Errors;
    std::string Warnings;
    bool RequestFailed = false;
  };

private:
  void Observe(vtkObject* object);

  Collected Messages;
  vtkSmartPointer<vtkCallbackCommand> Callback;
  std::vector<std::pair<vtkSmartPointer<vtkObject>, std::vector<unsigned long>>> Observed;
};

} // namespace pointdetail::io
