// PointDetail patch survey: the tallies, per model and overall, and the targets they are held to.
#pragma once

#include "PatchTrial.h"

#include <iosfwd>
#include <map>
#include <string>

namespace pointdetail::survey
{

/// One way of running the patches of a model: as a mesh or as its bare points.
struct RunTally
{
  int Tried = 0;
  int Accepted = 0;
  int Clean = 0;          // accepted and no ground-truth face folded
  Index Folded = 0;       // ground-truth faces folded, in all
  int SilentFolds = 0;    // folded by the ground truth, none by the parameterization's own count
  int FalseAlarms = 0;    // folded by the parameterization's own count, none by the ground truth
  int Shuffled = 0;       // run again with the points in another order
  int ShuffleDiffers = 0; // of those, another outcome (see SameOutcome)
  double Seconds = 0.0;
  std::map<std::string, int> Refusals; // by reason, numbers taken out

  void Add(const TrialOutcome& outcome);
  void Merge(const RunTally& other);
};

struct ModelTally
{
  std::string Name;
  Index Points = 0;
  int Drawn = 0;                       // seeds drawn
  int Disks = 0;                       // of those, a disk by the ground truth at R and 1.25 R
  std::map<std::string, int> NotDisks; // what the others were, by the ground truth
  RunTally Mesh, Cloud;

  void Merge(const ModelTally& other);
};

/// The reason of a refusal with its figures replaced by '#', so that alike refusals tally.
std::string ReasonKey(const std::string& message);

void PrintHeader(std::ostream& out);
void PrintModel(std::ostream& out, const ModelTally& model);
void PrintSummary(std::ostream& out, const std::string& title, const ModelTally& all);

/// Which targets decide CheckTargets' answer (all are printed).
enum class Targets
{
  All,
  Meshes // those that hold today: the meshes' disks accepted and folding nothing, and every
         // cloud patch the same under a shuffle
};

/// The targets of the survey (issue 13); prints each with its figure and returns whether those
/// of `which` hold. Analytic samplings are held to accepting and folding nothing at all.
bool CheckTargets(
  std::ostream& out, const ModelTally& meshes, const ModelTally& analytic, Targets which);

} // namespace pointdetail::survey
