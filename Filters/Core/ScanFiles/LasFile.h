// PointDetail core: ASPRS LAS 1.0 to 1.4 point clouds (point data record formats 0 to 10), read
// and written.
//
// Reading gives the positions (the records' integers times the scale plus the offset) and one
// column per field of the record under its LAS name: Intensity, ReturnNumber, NumberOfReturns,
// ScanDirectionFlag, EdgeOfFlightLine, Classification, Synthetic, KeyPoint, Withheld, Overlap and
// ScannerChannel (formats 6 to 10), ScanAngleRank (0 to 5) or ScanAngle (6 to 10), UserData,
// PointSourceId, GPSTime, Colors16 (the file's 16-bit RGB) with Colors (8-bit RGB from it),
// NearInfrared, the wave packet fields (4, 5, 9, 10), the extra bytes under the names of their
// Extra Bytes descriptors (or "LASExtraBytes"). The metadata keeps the public header block
// ("LASHeader"), the variable-length records ("LASVariableLengthRecords", with whatever follows
// them before the points) and LAS 1.4's extended ones ("LASExtendedVariableLengthRecords").
//
// Writing with that metadata gives a file of the same version, format, scale, offset and records:
// a point whose columns are unchanged gets the identical record. Without it, the format is
// chosen from the columns (GPSTime and colours) and the scale from the extent.
#pragma once

#include "PointTable.h"
#include "Progress.h"

#include <string>

namespace pointdetail::scan
{

/// Reads a LAS file, or `piece` of its points (their records alone; the header and VLRs whole).
/// Throws Error naming the file for anything malformed or truncated, and for LAZ (compressed
/// LAS) with how to convert it.
PointTable ReadLas(
  const std::string& path, const ProgressFunction& progress = {}, const ScanPiece& piece = {});

struct LasWriteOptions
{
  /// The point data record format; -1: the metadata's, else 0 to 3 (LAS 1.2) from the columns.
  int PointFormat = -1;
  /// The coordinates' resolution (the scale); 0: the metadata's, else 1e-7 of the extent.
  double Resolution = 0.0;
};

/// Writes `table` as a LAS file (see above). Throws Error naming the file on failure; an
/// existing file is replaced only once the new one is complete.
void WriteLas(const PointTable& table, const std::string& path, const LasWriteOptions& options = {},
  const ProgressFunction& progress = {});

/// The message for a LAZ file: it is not read, and how to convert it.
std::string LazRefusal(const std::string& path);

} // namespace pointdetail::scan
