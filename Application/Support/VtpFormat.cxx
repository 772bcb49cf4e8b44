// PointDetail application support: VTP files (see VtpFormat.h).
#include "VtpFormat.h"

#include "TextFileWriting.h"
#include "VtkReaderWriter.h"
#include "vtkPointDetailXMLPolyDataReader.h"

#include <vtkAbstractArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLPolyDataWriter.h>

#include <utility>

namespace pointdetail::io::detail
{
namespace
{

// vtkXMLPolyDataWriter writes every array as it is, but vtkXMLPolyDataReader refuses a file with a
// point array shorter than the points or a cell array shorter than the cells ("the data array in
// the element may be too short"): the copy of `data` the writer is given leaves such arrays out,
// so that the file reads back.
vtkSmartPointer<vtkPolyData> VtpWriterInput(vtkPolyData* data)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(data);
  const std::pair<vtkDataSetAttributes*, vtkIdType> attributes[] = {
    { copy->GetPointData(), copy->GetNumberOfPoints() },
    { copy->GetCellData(), copy->GetNumberOfCells() },
  };
  for (const auto& [arrays, count] : attributes)
  {
    for (int a = arrays->GetNumberOfArrays() - 1; a >= 0; --a)
    {
      if (arrays->GetAbstractArray(a)->GetNumberOfTuples() < count)
      {
        arrays->RemoveArray(a);
      }
    }
  }
  return copy;
}

} // namespace

vtkSmartPointer<vtkPolyData> ReadVtp(const std::string& path, std::string& error)
{
  // VTK's own reader fails on appended data where expat defers reparsing (Debian 12's current)
  return RunVtkReader<vtkPointDetailXMLPolyDataReader>(path, error);
}

bool WriteVtp(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  // Inline base64, not an appended block: expat 2.5.0-1+deb12u5 and later (Debian 12's
  // security updates) defer the parsing of large tokens, and ParaView 5.11's own XML reader
  // then fails on an appended block ("not well-formed (invalid token)"): inline files read in
  // ParaView too, not only with vtkPointDetailXMLPolyDataReader.
  writer->SetDataModeToBinary();
  // Into memory first: in this mode the writer frees a pointer twice when its file stream
  // fails (a full disk); the file is then written here, every error checked.
  writer->WriteToOutputStringOn();
  if (!RunVtkWriter(writer.Get(), VtpWriterInput(data).Get(), path, error))
  {
    return false;
  }
  const std::string contents = writer->GetOutputString();
  return WriteTextFile(
    temporaryPath, path,
    [&contents](std::string& buffer, const std::function<bool()>&) {
      buffer = contents;
      return true;
    },
    error);
}

} // namespace pointdetail::io::detail
