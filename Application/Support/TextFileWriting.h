// PointDetail application support: writing text files (OFF, XYZ, and VTP from memory): numbers as
// their shortest exact text, and a buffer written in blocks with every I/O error reported.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include <vtkType.h>

#include <functional>
#include <string>

class vtkDataArray;
class vtkPointSet;

namespace pointdetail::io::detail
{

// Shortest text that reads back to the same value. Normals (float arrays) are printed as float,
// "0.1" rather than a 17-digit expansion, as they are read back into float. Points are always
// printed as double: they are read back as double, and a float's shortest text can be off by
// half a float step (3e-5 at 1000).
void AppendNumber(std::string& out, double value, bool asFloat);

// Point i of `data` as "x y z", then its normal's "nx ny nz" when `normals` is given (its values
// as float when `normalsAreFloat`), without the line's end: an OFF or XYZ vertex line.
void AppendPointAndNormal(
  std::string& out, vtkPointSet* data, vtkIdType i, vtkDataArray* normals, bool normalsAreFloat);

// Writes the text `produce` appends to its buffer into the new file `temporaryPath`; messages name
// `path`, the file the caller means. `produce` calls `flush` now and then, which writes the
// buffer once it holds a block, and returns false (stopping) when `flush` does.
bool WriteTextFile(const std::string& temporaryPath, const std::string& path,
  const std::function<bool(std::string& buffer, const std::function<bool()>& flush)>& produce,
  std::string& error);

} // namespace pointdetail::io::detail
