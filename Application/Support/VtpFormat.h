// PointDetail application support: VTK XML polydata files (.vtp), read and written by VTK.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace pointdetail::io::detail
{

// Reads a VTP file (any data mode, any expat) with vtkPointDetailXMLPolyDataReader: everything,
// every array. Returns nullptr with `error` set when the reader (or its XML parser) fails.
vtkSmartPointer<vtkPolyData> ReadVtp(const std::string& path, std::string& error);

// Writes `data` (appended, everything) into the new file `temporaryPath` (messages name `path`),
// but for arrays shorter than the points or cells, which would make the file unreadable.
bool WriteVtp(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error);

} // namespace pointdetail::io::detail
