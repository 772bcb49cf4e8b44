// PointDetail application support: reading and writing point sets and meshes by file extension.
//
// Shared by the command-line tool and the editor. Every function reports failure through its
// return value and a message in `error` (naming the file, and the line where there is one); none
// throws or prints, and malformed files are rejected before VTK's readers see them.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <vector>

namespace pointdetail::io
{

/// The file formats known here, chosen by the extension of the path (case-insensitive).
enum class FileFormat
{
  Unknown,
  PLY, ///< Stanford PLY: points, normals, colours (uchar RGB/RGBA), faces; written binary
  OBJ, ///< Wavefront OBJ: points, normals, texture coordinates, faces, lines
  OFF, ///< Geomview OFF (also NOFF, COFF, CNOFF, STOFF...): points, normals, colours, faces
  XYZ, ///< text columns, one point a line: "x y z", "x y z nx ny nz"... or named by a header
  VTP, ///< VTK XML polydata: everything, every array
  Scan ///< a scanner's format: LAS, E57, PCD, PTS, PTX, TXT, ASC, CSV (vtkScanReader)
};

/// The format of `path` from its extension; Unknown if none fits.
FileFormat FormatFromPath(const std::string& path);

/// The extensions ReadPointSet and WritePointSet know, lower case with the dot (".ply", ...).
std::vector<std::string> SupportedExtensions();

/// Reads a point set or mesh. Returns nullptr and sets `error` when the file is missing or
/// unreadable, its extension is unknown, it is malformed or truncated, or it holds no points.
///
/// Normals come back as the point normals ("Normals", float), colours as uchar point scalars
/// ("RGB" or "RGBA"). A point cloud without cells gets one vertex cell per point, so that it
/// renders. OBJ, OFF, XYZ, the scanners' points and a binary PLY's (read in bulk, every vertex
/// property a named point array, a mesh's faces when they hold their corners alone) come in
/// double precision; an ascii PLY's, and a binary PLY's whose faces carry properties of their
/// own, in float (vtkPLYReader, which keeps those as cell data). A scan keeps every field of its
/// file as a named point array (see vtkScanReader). An OBJ file
/// keeps its vertices even where its faces give corners texture or normal indices of their own
/// (VTK's reader alone splits such vertices); such a vertex takes the first corner's values.
vtkSmartPointer<vtkPolyData> ReadPointSet(const std::string& path, std::string& error);

/// The names of a text file's columns for the reads that follow (vtkScanReader's Columns, as
/// "x,y,z,_,intensity,r,g,b"; the command line's --columns); "" (the default) takes them from
/// the file's header line, else from its number of values a line.
void SetTextColumns(const std::string& columns);

/// Writes `data` in the format of the extension of `path`. Returns false and sets `error` on
/// failure (no data, no points, non-finite coordinates, unknown extension, I/O error).
///
/// What each format keeps: PLY (binary) points (as float), point normals and uchar colours, and
/// polygons; OBJ points, normals, polygons and lines; OFF points, normals, colours and polygons
/// (triangle strips become triangles); XYZ and the scanners' formats points and every named
/// point array (see vtkScanWriter); VTP everything.
///
/// The file is written to a temporary file beside it that then replaces it, so a failure never
/// destroys an existing file.
bool WritePointSet(vtkPolyData* data, const std::string& path, std::string& error);

/// Gives a point set without any cells one vertex cell per point (so that it renders); leaves
/// data with cells alone.
void AddVertexCellsIfNone(vtkPolyData* data);

/// Writes a file safely: `writeTemporary` writes a new temporary file in the directory of `path`
/// (its name ends in the extension of `path`, in lower case); on success that file is flushed to
/// disk and renamed over `path`, keeping the permissions of an existing `path`. When
/// `writeTemporary` or the rename fails, the temporary file is removed and an existing `path` is
/// left untouched. A symbolic link at `path` is kept: the file it points to is the one replaced.
bool ReplaceFileSafely(const std::string& path,
  const std::function<bool(const std::string& temporaryPath, std::string& error)>& writeTemporary,
  std::string& error);

} // namespace pointdetail::io
