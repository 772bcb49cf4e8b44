// PointDetail application support: point set and mesh files (see PointSetIO.h).
//
// This file picks the format by the extension and hands over to the format's reader or writer;
// what is common to every format is done here: the checks of what a reader returns (cells must
// refer to existing points) and of what is to be written, the vertex cells of a point cloud, and
// the safe replacement of the file written.
//
// Where things are (all in Application/Support, in namespace pointdetail::io::detail):
// - one file a format: PlyFormat, ObjFormat, OffFormat, VtpFormat (ReadX, WriteX), and
//   ScanFormat for XYZ and the scanners' formats (vtkScanReader, vtkScanWriter);
// - the checks that walk a file before VTK's readers see it, as VTK's PLY and OBJ readers accept
//   garbage silently and can crash on truncated or inconsistent files: PlyFileCheck,
//   ObjFileCheck; and ObjVertexRestoration, which gives an OBJ file its vertices back;
// - PointSetChecks (the data read and to be written), PointArrays (normals, colours, texture
//   coordinates by role), VtkReaderWriter and VtkMessageCapture (running VTK's readers and
//   writers, their messages turned into ours);
// - TextParsing, WholeFileReading, TextFileWriting, FileNames (text and file helpers);
// - SafeFileReplacement.cxx (ReplaceFileSafely).
#include "PointSetIO.h"

#include "FileNames.h"
#include "ObjFormat.h"
#include "OffFormat.h"
#include "PlyFormat.h"
#include "PointSetChecks.h"
#include "ScanFormat.h"
#include "TextParsing.h"
#include "VtpFormat.h"

#include <vtkCellArray.h>
#include <vtkNew.h>

#include <cerrno>

#include <sys/stat.h>

namespace pointdetail::io
{
namespace
{

std::string UnknownExtensionMessage(const std::string& path)
{
  const std::string extension = detail::Extension(path);
  std::string known;
  for (const std::string& e : SupportedExtensions())
  {
    known += (known.empty() ? "" : ", ") + e;
  }
  return path + ": " +
    (extension.empty() ? std::string("no file extension")
                       : "unknown file extension " + detail::Quote(extension)) +
    " (known: " + known + ")";
}

} // namespace

FileFormat FormatFromPath(const std::string& path)
{
  const std::string extension = detail::ToLower(detail::Extension(path));
  if (extension == ".ply")
  {
    return FileFormat::PLY;
  }
  if (extension == ".obj")
  {
    return FileFormat::OBJ;
  }
  if (extension == ".off")
  {
    return FileFormat::OFF;
  }
  if (extension == ".xyz")
  {
    return FileFormat::XYZ;
  }
  if (extension == ".vtp")
  {
    return FileFormat::VTP;
  }
  return detail::IsScanFile(path) ? FileFormat::Scan : FileFormat::Unknown;
}

std::vector<std::string> SupportedExtensions()
{
  return { ".ply", ".obj", ".off", ".xyz", ".vtp", ".las", ".e57", ".pcd", ".pts", ".ptx", ".txt",
    ".asc", ".csv" };
}

void AddVertexCellsIfNone(vtkPolyData* data)
{
  if (!data || data->GetNumberOfCells() > 0 || data->GetNumberOfPoints() == 0)
  {
    return;
  }
  const vtkIdType n = data->GetNumberOfPoints();
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  data->SetVerts(verts);
}

void SetTextColumns(const std::string& columns)
{
  detail::TextColumns() = columns;
}

vtkSmartPointer<vtkPolyData> ReadPointSet(const std::string& path, std::string& error)
{
  error.clear();
  const FileFormat format = FormatFromPath(path);
  if (format == FileFormat::Unknown)
  {
    error = UnknownExtensionMessage(path);
    return nullptr;
  }
  struct stat info;
  if (stat(path.c_str(), &info) != 0)
  {
    error = path + ": " +
      (errno == ENOENT ? std::string("the file does not exist") : detail::SystemError());
    return nullptr;
  }
  if (!S_ISREG(info.st_mode))
  {
    error = path + ": not a regular file";
    return nullptr;
  }

  vtkSmartPointer<vtkPolyData> output;
  switch (format)
  {
    case FileFormat::PLY:
      output = detail::ReadPly(path, error);
      break;
    case FileFormat::OBJ:
      output = detail::ReadObj(path, error);
      break;
    case FileFormat::OFF:
      output = detail::ReadOff(path, error);
      break;
    case FileFormat::XYZ:
    case FileFormat::Scan:
      output = detail::ReadScanFile(path, error);
      break;
    case FileFormat::VTP:
      output = detail::ReadVtp(path, error);
      break;
    case FileFormat::Unknown:
      break;
  }
  if (!output || !detail::CheckReadData(output, path, error))
  {
    return nullptr;
  }
  AddVertexCellsIfNone(output);
  return output;
}

bool WritePointSet(vtkPolyData* data, const std::string& path, std::string& error)
{
  error.clear();
  const FileFormat format = FormatFromPath(path);
  if (format == FileFormat::Unknown)
  {
    error = UnknownExtensionMessage(path);
    return false;
  }
  if (!detail::CheckWritableData(data, path, error))
  {
    return false;
  }
  return ReplaceFileSafely(
    path,
    [&](const std::string& temporaryPath, std::string& writeError) {
      switch (format)
      {
        case FileFormat::PLY:
          return detail::WritePly(data, temporaryPath, path, writeError);
        case FileFormat::OBJ:
          return detail::WriteObj(data, temporaryPath, path, writeError);
        case FileFormat::OFF:
          return detail::WriteOff(data, temporaryPath, path, writeError);
        case FileFormat::XYZ:
        case FileFormat::Scan:
          return detail::WriteScanFile(data, temporaryPath, path, writeError);
        case FileFormat::VTP:
          return detail::WriteVtp(data, temporaryPath, path, writeError);
        case FileFormat::Unknown:
          break;
      }
      return false;
    },
    error);
}

} // namespace pointdetail::io
