#include "ScanFile.h"

#include "E57File.h"
#include "Error.h"
#include "ObjFile.h"
#include "OffFile.h"
#include "PlyFile.h"
#include "PtxFile.h"
#include "TextColumnsFile.h"
#include "TextLines.h"

namespace pointdetail::scan
{

ScanFormat ScanFormatFromPath(const std::string& path)
{
  // the extension of the file's name: after its last dot, which is not its first character
  const std::size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.find_last_of('.');
  if (dot == std::string::npos || dot == 0)
  {
    return ScanFormat::Unknown;
  }
  const std::string extension = Lowered(name.substr(dot));
  return extension == ".las"                                            ? ScanFormat::Las
    : extension == ".laz"                                               ? ScanFormat::Laz
    : extension == ".e57"                                               ? ScanFormat::E57
    : extension == ".pcd"                                               ? ScanFormat::Pcd
    : extension == ".ply"                                               ? ScanFormat::Ply
    : extension == ".pts"                                               ? ScanFormat::Pts
    : extension == ".ptx"                                               ? ScanFormat::Ptx
    : extension == ".xyz" || extension == ".txt" || extension == ".asc" ? ScanFormat::Xyz
    : extension == ".csv"                                               ? ScanFormat::Csv
    : extension == ".obj"                                               ? ScanFormat::Obj
    : extension == ".off"                                               ? ScanFormat::Off
                                                                        : ScanFormat::Unknown;
}

std::vector<std::string> ScanExtensions()
{
  return { ".las", ".e57", ".pcd", ".ply", ".pts", ".ptx", ".xyz", ".txt", ".asc", ".csv", ".obj",
    ".off" };
}

namespace
{
std::string KnownExtensions()
{
  std::string known;
  for (const std::string& extension : ScanExtensions())
  {
    known += (known.empty() ? "" : ", ") + extension;
  }
  return "(" + known + ")";
}
} // namespace

PointTable ReadScan(
  const std::string& path, const ScanReadOptions& options, const ProgressFunction& progress)
{
  switch (ScanFormatFromPath(path))
  {
    case ScanFormat::Las:
      return ReadLas(path, progress, options.Piece);
    case ScanFormat::Laz:
      throw Error(LazRefusal(path));
    case ScanFormat::E57:
      return ReadE57(path, progress);
    case ScanFormat::Pcd:
      return ReadPcd(path, progress);
    case ScanFormat::Ply:
      return ReadPly(path, progress, options.Piece);
    case ScanFormat::Pts:
      return ReadTextColumns(path, { options.Columns, true }, progress);
    case ScanFormat::Ptx:
      return ReadPtx(path, progress);
    case ScanFormat::Xyz:
    case ScanFormat::Csv:
      return ReadTextColumns(path, { options.Columns, false }, progress);
    case ScanFormat::Obj:
      return ReadObj(path, progress);
    case ScanFormat::Off:
      return ReadOff(path, progress);
    case ScanFormat::Unknown:
      break;
  }
  throw Error("'" + path + "' has no extension of a scan format " + KnownExtensions());
}

bool ScanReadsInPieces(const std::string& path)
{
  const ScanFormat format = ScanFormatFromPath(path);
  return format == ScanFormat::Las ||
    (format == ScanFormat::Ply && PlyReadsInPieces(ReadPlyLayout(path)));
}

void WriteScan(const PointTable& table, const std::string& path, const ScanWriteOptions& options,
  const ProgressFunction& progress)
{
  switch (ScanFormatFromPath(path))
  {
    case ScanFormat::Las:
      return WriteLas(table, path, options.Las, progress);
    case ScanFormat::Laz:
      throw Error(
        "cannot write '" + path + "': LAZ (compressed LAS) is not written here; write .las");
    case ScanFormat::E57:
      return WriteE57(table, path, progress);
    case ScanFormat::Pcd:
      return WritePcd(table, path, options.Pcd, progress);
    case ScanFormat::Ply:
    case ScanFormat::Obj:
    case ScanFormat::Off:
      throw Error("cannot write '" + path +
        "': PLY, OBJ and OFF are written by the point set files (io::WritePointSet), not here");
    case ScanFormat::Pts:
      return WriteTextColumns(table, path, TextLayout::Pts, progress);
    case ScanFormat::Ptx:
      return WritePtx(table, path, progress);
    case ScanFormat::Xyz:
      return WriteTextColumns(table, path, TextLayout::Spaces, progress);
    case ScanFormat::Csv:
      return WriteTextColumns(table, path, TextLayout::Commas, progress);
    case ScanFormat::Unknown:
      break;
  }
  throw Error("cannot write '" + path + "': its extension is not one of a scan format " +
    KnownExtensions() + " (PLY, OBJ and OFF are read here, written by the point set files)");
}

} // namespace pointdetail::scan
