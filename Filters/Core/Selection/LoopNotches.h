// PointDetail core, patch selection: notches of a mesh patch's rim.
//
// An edge of the patch's faces between two loop points that are not neighbours on the loop (a
// chord) cuts the disk in two. When the smaller part holds a vertex off the loop (a notch in
// the rim, one or two faces deep), the parameterization has no good place for it: the part's
// stretch of loop may land on one side of the rectangle with the chord, and then the notch's
// faces lie flat or turn over, however the rest is solved (Floater's dividing edges). Cutting
// the notch off makes the chord part of the loop.
#pragma once

#include "PatchSelection.h"

#include <array>
#include <vector>

namespace pointdetail
{

/// The faces (as in patch.Faces) of the notches of a patch that follows its faces (after
/// UseFaceBoundary): for every chord of the loop, the part it cuts off, when that part holds a
/// vertex off the loop and at most a quarter of the faces (a neck between two large parts is
/// no notch). Empty when there is none.
std::vector<std::array<Index, 3>> NotchFaces(const PatchSelection& patch);

} // namespace pointdetail
