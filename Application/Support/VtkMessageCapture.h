// PointDetail application support: catching what VTK's algorithms say (errors and warnings)
// instead of letting it go to VTK's output window, to report it as our own message. Used by the
// point set files (PointSetIO.h) and the editor's document.
#pragma once

#include <vtkCallbackCommand.h>
#include <vtkSmartPointer.h>

#include <string>

class vtkAlgorithm;

namespace pointdetail::io::detail
{

// What VTK said while an algorithm ran.
struct VtkMessages
{
  std::string Errors;
  std::string Warnings;
  bool Failed = false; // the executive saw a request fail
};

// From now on, collects the errors and warnings of `algorithm` and of its executive into
// `messages`, which must outlive the algorithm's run (the algorithm keeps the callback).
vtkSmartPointer<vtkCallbackCommand> CatchMessages(vtkAlgorithm* algorithm, VtkMessages& messages);

// The same for an algorithm that outlives the catching (a pipeline stage run again and again):
// the observers go when the scope ends.
class MessageScope
{
public:
  MessageScope(vtkAlgorithm* algorithm, VtkMessages& messages);
  ~MessageScope();
  MessageScope(const MessageScope&) = delete;
  MessageScope& operator=(const MessageScope&) = delete;

private:
  vtkAlgorithm* Algorithm;
  vtkSmartPointer<vtkCallbackCommand> Callback;
};

// Warnings alone do not fail a read or write (vtkPLYReader warns "Could not open PLY file" and
// then fails its request), but they explain a failure.
bool Failed(const VtkMessages& messages, vtkAlgorithm* algorithm);

// The errors, else the warnings, else `fallback`.
std::string Describe(const VtkMessages& messages, const std::string& fallback);

} // namespace pointdetail::io::detail
