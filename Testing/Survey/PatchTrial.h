// PointDetail patch survey: one patch through the selection and the parameterization, judged by
// the ground truth.
#pragma once

#include "SurveyCorpus.h"

#include <string>

namespace pointdetail::survey
{

struct TrialOutcome
{
  bool Accepted = false;
  std::string Refusal; // the message of the stage that refused
  std::string Warnings; // what the stages warned of
  Index PatchPoints = 0;
  FoldCount Folds;     // by the ground truth's faces
  Index OwnFolds = -1; // FoldedFacesAfter as the parameterization reports it (-1: none)
  double Seconds = 0.0;
};

/// Selects the patch of `radius` around the point nearest to `seed` of the model, as a mesh
/// (its faces given to the stages) or as its bare points, and parameterizes it with the
/// command line's settings (a fifth of the points solved from 5000 on, at most 20000).
/// With `dump` (a file name without extension), a refused or folded patch is written there for
/// inspection: `dump.vtp`, the parameterization's output (or the selection's, when that is what
/// refused) with the ground truth's faces among its points as polygons and cell data `Folded`.
TrialOutcome RunTrial(const SurveyModel& model, bool asMesh, const Vector3& seed, double radius,
  const std::string& dump = {});

} // namespace pointdetail::survey
