// PointDetail core: Stanford PLY files (ascii, binary little and big endian) read in bulk: the
// vertex element's every property, and the faces.
//
// x, y, z give the positions; nx, ny, nz (or normal_x...) Normals; red, green, blue [alpha] (or
// diffuse_red...) Colors (uint8); u, v (or s, t, texture_u, texture_v) TextureCoordinates; every
// other scalar property of the vertices a column of its name and type (a list property of the
// vertices is refused). The faces' vertex_indices (or vertex_index) lists become the table's
// faces; other elements are skipped.
#pragma once

#include "PointTable.h"
#include "Progress.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace pointdetail::scan
{

/// What a PLY file's header declares.
struct PlyLayout
{
  bool Binary = false;
  std::uint64_t Vertices = 0;
  std::uint64_t Faces = 0;
  /// Whether the faces hold their vertex index lists alone (no colours or flags of their own).
  bool FacesHoldIndicesOnly = true;
};

/// The value type a PLY header names ("uchar", "float32", ...); false for a name PLY does not
/// have.
bool PlyValueType(std::string_view name, ValueType& type);

/// Reads the header of the PLY file at `path` only. Throws Error as ReadPly for a malformed one.
PlyLayout ReadPlyLayout(const std::string& path);

/// Reads a PLY file, or `piece` of its vertices where it is a binary point cloud (no faces; a
/// mesh or an ascii file is read whole). Throws Error naming the file (and the header line) when
/// it is malformed or truncated, or a face uses a vertex the file does not have.
PointTable ReadPly(
  const std::string& path, const ProgressFunction& progress = {}, const ScanPiece& piece = {});

/// Whether ReadPly reads `layout`'s file in pieces: a binary point cloud.
inline bool PlyReadsInPieces(const PlyLayout& layout)
{
  return layout.Binary && layout.Faces == 0;
}

} // namespace pointdetail::scan
