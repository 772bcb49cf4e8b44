// Test helper: a synthetic patch with its base surface (fitted from 4 x 4 spans) and its detail
// over it, for the tests of the stages after the extraction.
#pragma once

#include "DetailExtraction.h"
#include "MultilevelBSplineFit.h"
#include "SyntheticPatches.h"

#include <utility>

namespace pointdetail::synthetic
{

struct DetailedPatch
{
  GridPatch Patch;
  BSplineLattice Lattice;
  DetailExtractionResult Detail;

  explicit DetailedPatch(GridPatch patch, int levels = 3)
    : Patch(std::move(patch))
  {
    MultilevelFitOptions options;
    options.NumberOfLevels = levels;
    options.InitialSpansU = options.InitialSpansV = 4;
    this->Lattice = FitMultilevelBSpline(this->Patch.UV, this->Patch.Points, {}, options).Lattice;
    this->Detail =
      ExtractDetail(this->Lattice, this->Patch.UV, this->Patch.Points, this->Patch.Normals, {});
  }
};

} // namespace pointdetail::synthetic
