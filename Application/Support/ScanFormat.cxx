// PointDetail application support: scanner formats (see ScanFormat.h).
#include "ScanFormat.h"

#include "VtkMessageCapture.h"
#include "vtkScanReader.h"
#include "vtkScanWriter.h"

#include <vtkNew.h>

namespace pointdetail::io::detail
{

bool IsScanFile(const std::string& path)
{
  return vtkScanReader::CanReadFile(path.c_str()) && path.size() >= 4 &&
    path.compare(path.size() - 4, 4, ".vtp") != 0 && path.compare(path.size() - 4, 4, ".VTP") != 0;
}

std::string& TextColumns()
{
  static std::string columns;
  return columns;
}

vtkSmartPointer<vtkPolyData> ReadScanFile(const std::string& path, std::string& error)
{
  vtkNew<vtkScanReader> reader;
  const VtkMessageCapture messages(reader);
  reader->SetFileName(path.c_str());
  if (!TextColumns().empty())
  {
    reader->SetColumns(TextColumns().c_str());
  }
  reader->Update();
  if (messages.Failed(reader))
  {
    // the reader's messages name the file already
    error = messages.Describe(path + ": the reader failed");
    return nullptr;
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->ShallowCopy(reader->GetOutput());
  return output;
}

bool WriteScanFile(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error)
{
  vtkNew<vtkScanWriter> writer;
  const VtkMessageCapture messages(writer);
  writer->SetFileName(temporaryPath.c_str());
  writer->SetInputData(data);
  if (writer->Write() != 1 || messages.Failed(writer))
  {
    error = "cannot write '" + path + "': " + messages.Describe("the writer failed");
    return false;
  }
  return true;
}

} // namespace pointdetail::io::detail
