// Fuzz target: a file read by vtkScanReader directly (POINTDETAIL_FUZZ_EXTENSION: ".ply", ".obj"
// or ".off", whose core readers the point set files use for binary PLY clouds only).
//
// Whatever the bytes, the reader gives points or fails its update with an error; it must not
// crash, hang or ask for more memory than the file could describe.
#include "FuzzInputFile.h"
#include "vtkScanReader.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cstdio>
#include <cstdlib>

#ifndef POINTDETAIL_FUZZ_EXTENSION
#error "POINTDETAIL_FUZZ_EXTENSION (the format's extension) must be defined"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string path =
    pointdetail::fuzz::FuzzInputFile::WriteQuietly(POINTDETAIL_FUZZ_EXTENSION, data, size);
  if (path.empty())
  {
    return 0;
  }
  vtkNew<vtkScanReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  if (!output)
  {
    std::fprintf(stderr, "vtkScanReader gave no output\n");
    std::abort();
  }
  return 0;
}
