// Fuzz target: the summary file of parallel VTK XML polydata (.pvtp), read by
// vtkPointDetailXMLPPolyDataReader as the MPI runs read their input.
//
// Beside the summary lies one valid piece ("piece0.vtp", three points), so that inputs which
// name it reach the reading of pieces; an input may name any other file, or none.
#include "FuzzInputFile.h"
#include "VtkMessageCapture.h"
#include "vtkPointDetailXMLPPolyDataReader.h"

#include <vtkNew.h>
#include <vtkObject.h>

#include <cstring>

namespace
{

const char* const ValidPiece = R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <PolyData>
    <Piece NumberOfPoints="3" NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="1">
      <PointData Normals="Normals">
        <DataArray type="Float32" Name="Normals" NumberOfComponents="3" format="ascii">0 0 1 0 0 1 0 0 1</DataArray>
      </PointData>
      <Points>
        <DataArray type="Float32" Name="Points" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0</DataArray>
      </Points>
      <Polys>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 1 2</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">3</DataArray>
      </Polys>
    </Piece>
  </PolyData>
</VTKFile>
)";

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  using pointdetail::fuzz::FuzzInputFile;
  static const bool prepared = [] {
    vtkObject::GlobalWarningDisplayOff(); // a reader's complaints are the expected outcome
    return !FuzzInputFile::Write(
      "piece0.vtp", reinterpret_cast<const uint8_t*>(ValidPiece), std::strlen(ValidPiece))
              .empty();
  }();
  const std::string path = FuzzInputFile::Write("summary.pvtp", data, size);
  if (!prepared || path.empty())
  {
    return 0;
  }
  vtkNew<vtkPointDetailXMLPPolyDataReader> reader;
  const pointdetail::io::VtkMessageCapture messages(reader);
  reader->SetParserErrorObserver(messages.Command());
  reader->SetReaderErrorObserver(messages.Command());
  reader->SetFileName(path.c_str());
  reader->Update();
  return 0;
}
