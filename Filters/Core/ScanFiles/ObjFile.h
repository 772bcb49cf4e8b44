// PointDetail core: Wavefront OBJ files (a mesh or a point set as text), read.
//
// Read: the vertices "v x y z [w]" (and "v x y z r g b", the vertex colours some scanners'
// software writes), the normals "vn", the texture coordinates "vt", and the faces
// "f v[/vt][/vn] ..." (1-based; negative: counted back from the last one read). A vertex takes
// the normal and texture coordinates of the first corner that gives them. Everything else
// (groups, materials, lines, points) is skipped. Reading gives the positions, Normals (float32),
// TextureCoordinates (float32), Colors (uint8 RGB) and the faces.
#pragma once

#include "PointTable.h"
#include "Progress.h"

#include <string>

namespace pointdetail::scan
{

/// Reads an OBJ file. Throws Error "path:line: ..." when malformed.
PointTable ReadObj(const std::string& path, const ProgressFunction& progress = {});

} // namespace pointdetail::scan
