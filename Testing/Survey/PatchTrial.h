// PointDetail patch survey: one patch through the selection and the parameterization, judged by
// the ground truth.
#pragma once

#include "SurveyCorpus.h"

#include <string>
#include <utility>
#include <vector>

namespace pointdetail::survey
{

struct TrialOutcome
{
  bool Accepted = false;
  std::string Refusal;  // the message of the stage that refused
  std::string Warnings; // what the stages warned of
  Index PatchPoints = 0;
  FoldCount Folds;     // by the ground truth's faces
  Index OwnFolds = -1; // FoldedFacesAfter as the parameterization reports it (-1: none)
  double Seconds = 0.0;
  std::vector<std::pair<Index, Vector2>>
    Parameters; // (model point, UV) of an accepted patch, by point
};

/// Selects the patch of `radius` around the point nearest to `seed` of the model, as a mesh
/// (its faces given to the stages) or as its bare points, and parameterizes it with the
/// command line's settings (a fifth of the points solved from 5000 on, at most 20000).
/// With `dump` (a file name without extension), a refused or folded patch is written there for
/// inspection: `dump.vtp`, the parameterization's output (or the selection's, when that is what
/// refused) with the ground truth's faces among its points as polygons and cell data `Folded`.
/// With `order`, the stages get the model's points in that order (input point i is the model's
/// point order[i]); the outcome speaks of the model's points all the same.
TrialOutcome RunTrial(const SurveyModel& model, bool asMesh, const Vector3& seed, double radius,
  const std::string& dump = {}, const std::vector<Index>* order = nullptr);

/// How the outcome `b` of a patch differs from `a`, or nothing when they agree: both refused for
/// the same reason, or both accepted with the same points and parameters within `tolerance`.
std::string OutcomeDifference(const TrialOutcome& a, const TrialOutcome& b, double tolerance);

} // namespace pointdetail::survey
