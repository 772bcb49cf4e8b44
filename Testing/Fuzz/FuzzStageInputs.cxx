// Fuzz target: a VTP file as the stages take it. The file is read by io::ReadPointSet and then
// given to vtkGeometricDetailMapping as both of its inputs: the detail (`UV`, `Detail`,
// `DetailNormal`) and the base surface lattice (`LatticeDimensions`, `ParameterBounds` and the
// control points), whose every array and count comes from the file.
//
// The filter must map or refuse (an error and a failed update), never crash or read out of
// bounds, whatever the arrays' types, lengths and values.
#include "FuzzInputFile.h"
#include "PointSetIO.h"
#include "vtkGeometricDetailMapping.h"

#include <vtkNew.h>
#include <vtkObject.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = [] {
    vtkObject::GlobalWarningDisplayOff(); // a refusal's message is the expected outcome
    return true;
  }();
  (void)quiet;
  const std::string path = pointdetail::fuzz::FuzzInputFile::Write("stage.vtp", data, size);
  std::string error;
  const vtkSmartPointer<vtkPolyData> input =
    path.empty() ? nullptr : pointdetail::io::ReadPointSet(path, error);
  if (!input)
  {
    return 0;
  }
  vtkNew<vtkGeometricDetailMapping> mapping;
  mapping->SetInputData(0, input);
  mapping->SetLatticeData(input);
  mapping->Update();
  return 0;
}
