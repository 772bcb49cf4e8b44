// PointDetail application support: running one of VTK's readers or writers with its messages
// caught, so that a failure comes back as a message naming the file.
// Private to the point set files (PointSetIO.h): not part of the public API.
#pragma once

#include "TextParsing.h"
#include "VtkMessageCapture.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLReader.h>

#include <functional>
#include <string>
#include <type_traits>

namespace pointdetail::io::detail
{

// Reads `path` with a new `Reader` (vtkPLYReader, vtkOBJReader, vtkXMLPolyDataReader...). Returns
// a copy of its output, or nullptr with `error` set ("path: what the reader said").
// `configure`, when given, is called with the reader before it runs (to read from a string).
template <typename Reader>
vtkSmartPointer<vtkPolyData> RunVtkReader(const std::string& path, std::string& error,
  const std::function<void(Reader*)>& configure = nullptr)
{
  vtkNew<Reader> reader;
  const VtkMessageCapture messages(reader);
  if constexpr (std::is_base_of_v<vtkXMLReader, Reader>)
  {
    // the XML parser reports syntax errors itself, not through the reader
    reader->SetParserErrorObserver(messages.Command());
    reader->SetReaderErrorObserver(messages.Command());
  }
  reader->SetFileName(path.c_str());
  if (configure)
  {
    configure(reader);
  }
  reader->Update();
  if (messages.Failed(reader))
  {
    error = path + ": " + messages.Describe("the reader failed");
    return nullptr;
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->ShallowCopy(reader->GetOutput());
  return output;
}

// Writes `data` with `writer`, its file name already set. False with `error` set ("cannot write
// 'path': what the writer said") when the writer fails or reports an error.
template <typename Writer>
bool RunVtkWriter(Writer* writer, vtkPolyData* data, const std::string& path, std::string& error)
{
  const VtkMessageCapture messages(writer);
  writer->SetInputData(data);
  if (writer->Write() != 1 || messages.Failed(writer))
  {
    error = "cannot write '" + path + "': " + messages.Describe(SystemError());
    return false;
  }
  return true;
}

} // namespace pointdetail::io::detail
