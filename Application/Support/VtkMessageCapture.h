// PointDetail application support: catching what VTK's readers and writers say (errors and
// warnings) instead of letting it go to VTK's output window, to report it as our own message.
// Private to the point set files (PointSetIO.h): not part of the public API.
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

// Warnings alone do not fail a read or write (vtkPLYReader warns "Could not open PLY file" and
// then fails its request), but they explain a failure.
bool Failed(const VtkMessages& messages, vtkAlgorithm* algorithm);

// The errors, else the warnings, else `fallback`.
std::string Describe(const VtkMessages& messages, const std::string& fallback);

} // namespace pointdetail::io::detail
