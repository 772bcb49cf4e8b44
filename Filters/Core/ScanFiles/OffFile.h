// PointDetail core: Geomview OFF files (a mesh or a point set as text), read.
//
// The keyword line is OFF with the prefixes of what each vertex line adds: ST texture
// coordinates, C a colour, N a normal (in the order x y z [nx ny nz] [r g b [a]] [s t]); then the
// counts "vertices faces edges" (on the keyword's line or the next), the vertices, and the faces
// "n i1 ... in [colour]". Comments (#) and blank lines are skipped. Reading gives the positions,
// Normals (float32), Colors (uint8 RGB or RGBA: 0 to 1 floats are scaled), TextureCoordinates
// (float32) and the faces. The 4OFF, nOFF and binary variants are refused.
#pragma once

#include "PointTable.h"
#include "Progress.h"

#include <string>

namespace pointdetail::scan
{

/// Reads an OFF file. Throws Error "path:line: ..." when malformed or truncated.
PointTable ReadOff(const std::string& path, const ProgressFunction& progress = {});

} // namespace pointdetail::scan
