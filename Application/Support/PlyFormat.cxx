// PointDetail application support: PLY files (see PlyFormat.h).
#include "PlyFormat.h"

#include "PlyFile.h"
#include "PlyFileCheck.h"
#include "PointArrays.h"
#include "ScanFormat.h"
#include "VtkReaderWriter.h"
#include "WholeFileReading.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <exception>

namespace pointdetail::io::detail
{
namespace
{

// The copy of `data` vtkPLYWriter is given, and in `colors` the point colours it is to write (or
// nullptr). The writer takes the normals and the texture coordinates attributes for float arrays:
// a double texture coordinate array (as the pipeline's filters leave "UV") made it dereference a
// null pointer, double normals it dropped with a warning. It finds the colours by name, and reads
// face colours from the cell array of that name, as many as there are polygons.
vtkSmartPointer<vtkPolyData> PlyWriterInput(vtkPolyData* data, vtkUnsignedCharArray*& colors)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(data);
  vtkPointData* points = copy->GetPointData();
  // float copies, or none (setting nullptr unsets the attribute and removes its array)
  vtkDataArray* normals = FindNormals(data);
  points->SetNormals(normals ? AsFloatArray(normals).Get() : nullptr);
  vtkDataArray* tcoords = FindTextureCoordinates(data);
  points->SetTCoords(tcoords ? AsFloatArray(tcoords).Get() : nullptr);

  colors = FindColors(data);
  if (!colors)
  {
    return copy;
  }
  const char* name = colors->GetName();
  if (!name || !*name || points->GetArray(name) != colors)
  {
    // a name that finds these colours (an array of the same name earlier is replaced)
    auto named = vtkSmartPointer<vtkUnsignedCharArray>::New();
    named->ShallowCopy(colors);
    named->SetName(name && *name ? name : colors->GetNumberOfComponents() == 4 ? "RGBA" : "RGB");
    points->AddArray(named);
    colors = named;
  }
  vtkCellData* cells = copy->GetCellData();
  auto* faceColors = vtkUnsignedCharArray::SafeDownCast(cells->GetArray(colors->GetName()));
  if (faceColors && faceColors->GetNumberOfTuples() < copy->GetNumberOfPolys())
  {
    cells->RemoveArray(colors->GetName());
  }
  return copy;
}

// A binary PLY in bulk: a scanner's export of tens of millions of points in a tenth of the time
// vtkPLYReader takes (a mesh's faces in a quarter), every vertex property kept. The colours and the
// texture coordinates get the names vtkPLYReader gives them (RGB, RGBA, TCoords), which the rest
// of the application knows. Null (and no message) for what the bulk reader does not take, as a
// vertex property that is a list: vtkPLYReader's then.
vtkSmartPointer<vtkPolyData> ReadBinaryPlyInBulk(const std::string& path)
{
  std::string error;
  vtkSmartPointer<vtkPolyData> data = ReadScanFile(path, error);
  if (!data)
  {
    return nullptr;
  }
  vtkPointData* arrays = data->GetPointData();
  if (vtkDataArray* colors = arrays->GetArray("Colors"))
  {
    colors->SetName(colors->GetNumberOfComponents() == 4 ? "RGBA" : "RGB");
  }
  if (vtkDataArray* tcoords = arrays->GetArray("TextureCoordinates"))
  {
    tcoords->SetName("TCoords");
  }
  return data;
}

} // namespace

vtkSmartPointer<vtkPolyData> ReadPly(const std::string& path, std::string& error)
{
  // a binary point cloud, a scanner's export, or a binary mesh whose faces are their corners
  // alone: read once, in bulk; a file the bulk reader does not take goes the checked way below,
  // for the check's message or vtkPLYReader (which keeps the faces' own properties)
  scan::PlyLayout layout;
  try
  {
    layout = scan::ReadPlyLayout(path);
  }
  catch (const std::exception&)
  {
    layout = scan::PlyLayout(); // (its message is the check's)
  }
  if (layout.Binary && (layout.Faces == 0 || layout.FacesHoldIndicesOnly))
  {
    if (auto cloud = ReadBinaryPlyInBulk(path))
    {
      return cloud;
    }
  }
  std::string contents;
  long long vertices = 0, faces = 0;
  bool ascii = false;
  if (!ReadWholeFile(path, contents, error) ||
    !CheckPlyFile(contents, path, vertices, faces, error, &ascii))
  {
    return nullptr;
  }
  if (ascii && contents.back() != '\n')
  {
    // vtkPLY asserts on a last line without its newline: it reads the text given one
    contents += '\n';
    return RunVtkReader<vtkPLYReader>(path, error, [&contents](vtkPLYReader* reader) {
      reader->ReadFromInputStringOn();
      reader->SetInputString(contents);
    });
  }
  contents = std::string(); // the reader reads the file again
  return RunVtkReader<vtkPLYReader>(path, error);
}

bool WritePly(
  vtkPolyData* data, const std::string& temporaryPath, const std::string& path, std::string& error)
{
  vtkUnsignedCharArray* colors = nullptr;
  auto copy = PlyWriterInput(data, colors);
  vtkNew<vtkPLYWriter> writer;
  writer->SetFileName(temporaryPath.c_str());
  writer->SetFileTypeToBinary();
  if (colors)
  {
    writer->SetColorModeToDefault();
    writer->SetArrayName(colors->GetName());
    writer->SetEnableAlpha(colors->GetNumberOfComponents() == 4);
  }
  else
  {
    writer->SetColorModeToOff();
  }
  if (!RunVtkWriter(writer.Get(), copy, path, error))
  {
    return false;
  }
  // vtkPLY does not check its fwrite calls: read the file back to catch a short write
  std::string contents;
  long long vertices = 0, faces = 0;
  if (!ReadWholeFile(temporaryPath, contents, error) ||
    !CheckPlyFile(contents, path, vertices, faces, error) || vertices != data->GetNumberOfPoints())
  {
    error = "cannot write '" + path + "': the file written is incomplete" +
      (error.empty() ? std::string() : " (" + error + ")");
    return false;
  }
  return true;
}

} // namespace pointdetail::io::detail
