// PointDetail core: removing the fold-overs a parameterization leaves in a mesh's faces.
//
// When the points come with faces (a scan's mesh, consistently wound), every face must turn the
// same way in UV. Faces that turn against the majority are folded over; around each, the free
// vertices (two rings of them) move, pass after pass, to the inverse-distance average of their
// mesh neighbours: Tutte's convex-combination step, local to the defects. The fixed vertices
// (the boundary loop) stay. A few passes remove the slivers a meshless solve leaves.
#pragma once

#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail
{

struct UntanglingReport
{
  Index Before = 0; // faces turning against the majority
  Index After = 0;
  int Passes = 0;
};

UntanglingReport UntangleOverMesh(Points2& uv, const Points3& points,
  const std::vector<std::array<Index, 3>>& triangles, const std::vector<char>& fixed, int maximumPasses = 50);

} // namespace pointdetail
