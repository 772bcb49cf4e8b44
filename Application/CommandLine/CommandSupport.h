// PointDetail command line: what every subcommand does the same way: read and write point
// sets by extension, and fail with a message.
#pragma once

#include <vtkSmartPointer.h>

#include <stdexcept>
#include <string>

class vtkPolyData;

namespace pointdetail::cli
{

/// A failure to report to the user (bad file, failed stage); exit code 1.
class CommandError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Reads PLY, OBJ, OFF, XYZ or VTP; throws CommandError with the reason.
vtkSmartPointer<vtkPolyData> ReadInput(const std::string& path);

/// Writes by extension, through a temporary file; throws CommandError with the reason.
void WriteOutput(vtkPolyData* data, const std::string& path);

/// The diagonal of the data's bounding box.
double Diagonal(vtkPolyData* data);

} // namespace pointdetail::cli
