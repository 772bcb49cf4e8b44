// PointDetail application support: Geomview OFF files (OFF, NOFF, COFF, CNOFF, STOFF...), read
// and written here (VTK has no OFF reader).
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace pointdetail::io::detail
{

// Reads an ASCII OFF file: points (double), normals (NOFF, float "Normals"), colours (COFF, as
// bytes 0..255 or fractions 0..1; uchar "RGB" or "RGBA" scalars), texture coordinates (ST, float)
// and faces (polygons; faces of 2 and 1 vertices become lines and vertex cells). Face colours are
// checked but not kept. Returns nullptr with `error` set ("path:line: ...") when malformed.
vtkSmartPointer<vtkPolyData> ReadOff(const std::string& path, std::string& error);

// Writes `data` as [C][N]OFF into the new file `temporaryPath` (messages name `path`): points,
// normals, uchar colours and polygons, triangle strips as triangles.
bool WriteOff(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error);

} // namespace pointdetail::io::detail
