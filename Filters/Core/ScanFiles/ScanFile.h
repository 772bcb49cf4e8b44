// PointDetail core: the scan file formats by extension, read into and written from a PointTable.
#pragma once

#include "LasFile.h"
#include "PcdFile.h"
#include "PointTable.h"
#include "Progress.h"

#include <string>
#include <vector>

namespace pointdetail::scan
{

enum class ScanFormat
{
  Unknown,
  Las, ///< ASPRS LAS 1.0 to 1.4 (.las)
  E57, ///< ASTM E57 (.e57)
  Laz, ///< compressed LAS (.laz): refused, with how to convert it
  Pcd, ///< Point Cloud Library PCD 0.7 (.pcd)
  Ply, ///< Stanford PLY (.ply), read only here (every vertex property, the faces)
  Pts, ///< Leica PTS (.pts)
  Ptx, ///< Leica PTX (.ptx)
  Xyz, ///< text columns (.xyz, .txt, .asc)
  Csv, ///< comma-separated columns with a header (.csv)
  Obj, ///< Wavefront OBJ (.obj), read only here
  Off  ///< Geomview OFF (.off), read only here
};

/// The format of `path` from its extension (case-insensitive).
ScanFormat ScanFormatFromPath(const std::string& path);

/// The extensions of the formats read here (all but .ply, .obj and .off also written), lower
/// case with the dot.
std::vector<std::string> ScanExtensions();

struct ScanReadOptions
{
  /// The columns of a text file (see TextColumnsFile.h); empty: from the file.
  std::string Columns;
  /// The part of the points to read where the file's records have one size (ScanReadsInPieces:
  /// LAS, a binary PLY point cloud); the other formats are read whole whatever it says.
  ScanPiece Piece;
};

struct ScanWriteOptions
{
  LasWriteOptions Las;
  PcdEncoding Pcd = PcdEncoding::Binary;
};

/// Reads the scan at `path`. Throws Error naming the file when it cannot be read, is malformed
/// or truncated, or its extension is not one of ScanExtensions().
PointTable ReadScan(const std::string& path, const ScanReadOptions& options = {},
  const ProgressFunction& progress = {});

/// Whether ReadScan reads a piece of `path` alone (LAS, a binary PLY point cloud), not the
/// whole file. Throws Error as ReadScan for a PLY whose header is malformed.
bool ScanReadsInPieces(const std::string& path);

/// Writes `table` in the format of the extension of `path`. Throws Error naming the file.
void WriteScan(const PointTable& table, const std::string& path,
  const ScanWriteOptions& options = {}, const ProgressFunction& progress = {});

} // namespace pointdetail::scan
