// PointDetail application support: the scanners' formats (LAS, E57, PCD, PTS, PTX and text
// columns: XYZ, TXT, ASC, CSV), read and written by vtkScanReader and vtkScanWriter.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace pointdetail::io::detail
{

/// True when the extension of `path` is one of vtkScanReader's scanner formats.
bool IsScanFile(const std::string& path);

/// The columns SetTextColumns named ("" unless it was called).
std::string& TextColumns();

/// Reads a scan: double points, every field a named point array. Returns nullptr with `error`
/// set (naming the file, and the line of a text file) when it cannot be read.
vtkSmartPointer<vtkPolyData> ReadScanFile(const std::string& path, std::string& error);

/// Writes the points of `data` and every named point array into the new file `temporaryPath`
/// (messages name `path`), in the format of `path`'s extension.
bool WriteScanFile(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error);

} // namespace pointdetail::io::detail
