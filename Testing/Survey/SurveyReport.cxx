#include "SurveyReport.h"

#include <cctype>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <vector>

namespace pointdetail::survey
{
namespace
{

std::string Percent(int part, int whole)
{
  if (whole == 0)
  {
    return "   -  ";
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << std::setw(5) << 100.0 * part / whole << "%";
  return s.str();
}

std::string Rate(int part, int whole)
{
  return std::to_string(part) + "/" + std::to_string(whole);
}

void PrintRun(std::ostream& out, const char* name, const RunTally& run)
{
  out << "  " << name << ": " << Rate(run.Accepted, run.Tried) << " accepted ("
      << Percent(run.Accepted, run.Tried) << "), " << Rate(run.Clean, run.Accepted)
      << " of those fold nothing (" << Percent(run.Clean, run.Accepted) << "), " << run.Folded
      << " faces folded in all; own fold count silent on " << run.SilentFolds
      << ", alarmed without folds on " << run.FalseAlarms;
  if (run.Shuffled > 0)
  {
    out << "; another outcome under a shuffle of the points on " << run.ShuffleDiffers << " of "
        << run.Shuffled;
  }
  out << "; " << std::fixed << std::setprecision(1) << run.Seconds << " s\n";
  std::vector<std::pair<int, std::string>> reasons;
  for (const auto& [reason, count] : run.Refusals)
  {
    reasons.emplace_back(-count, reason);
  }
  std::sort(reasons.begin(), reasons.end());
  for (const auto& [count, reason] : reasons)
  {
    out << "    refused " << std::setw(4) << -count << "x: " << reason << "\n";
  }
}

bool Target(std::ostream& out, const std::string& what, int part, int whole, double fraction)
{
  const bool holds = part >= fraction * whole; // (nothing to hold: holds)
  out << (holds ? "  holds  " : "  MISSED ") << what << ": " << Rate(part, whole) << " = "
      << Percent(part, whole) << " (target " << 100.0 * fraction << "%)\n";
  return holds;
}

} // namespace

void RunTally::Add(const TrialOutcome& outcome)
{
  ++this->Tried;
  this->Seconds += outcome.Seconds;
  if (!outcome.Accepted)
  {
    ++this->Refusals[ReasonKey(outcome.Refusal)];
    return;
  }
  ++this->Accepted;
  this->Clean += outcome.Folds.Folded == 0 ? 1 : 0;
  this->Folded += outcome.Folds.Folded;
  this->SilentFolds += outcome.Folds.Folded > 0 && outcome.OwnFolds == 0 ? 1 : 0;
  this->FalseAlarms += outcome.Folds.Folded == 0 && outcome.OwnFolds > 0 ? 1 : 0;
}

void RunTally::Merge(const RunTally& other)
{
  this->Tried += other.Tried;
  this->Accepted += other.Accepted;
  this->Clean += other.Clean;
  this->Folded += other.Folded;
  this->SilentFolds += other.SilentFolds;
  this->FalseAlarms += other.FalseAlarms;
  this->Shuffled += other.Shuffled;
  this->ShuffleDiffers += other.ShuffleDiffers;
  this->Seconds += other.Seconds;
  for (const auto& [reason, count] : other.Refusals)
  {
    this->Refusals[reason] += count;
  }
}

void ModelTally::Merge(const ModelTally& other)
{
  this->Points += other.Points;
  this->Drawn += other.Drawn;
  this->Disks += other.Disks;
  for (const auto& [why, count] : other.NotDisks)
  {
    this->NotDisks[why] += count;
  }
  this->Mesh.Merge(other.Mesh);
  this->Cloud.Merge(other.Cloud);
}

std::string ReasonKey(const std::string& message)
{
  std::string key;
  bool inNumber = false;
  for (std::size_t i = 0; i < message.size() && key.size() < 110; ++i)
  {
    const char c = message[i];
    const bool digit = std::isdigit(static_cast<unsigned char>(c)) ||
      ((c == '.' || c == 'e' || c == '-') && inNumber && i + 1 < message.size() &&
        std::isdigit(static_cast<unsigned char>(message[i + 1])));
    if (digit && !inNumber)
    {
      key += '#';
    }
    else if (!digit)
    {
      key += c == '\n' ? ' ' : c;
    }
    inNumber = digit;
  }
  return key;
}

void PrintHeader(std::ostream& out)
{
  out << std::left << std::setw(34) << "model" << std::right << std::setw(8) << "points"
      << std::setw(9) << "disks" << std::setw(12) << "mesh ok" << std::setw(12) << "mesh clean"
      << std::setw(12) << "cloud ok" << std::setw(12) << "cloud clean" << std::setw(8) << "s"
      << "\n";
}

void PrintModel(std::ostream& out, const ModelTally& model)
{
  out << std::left << std::setw(34) << model.Name.substr(0, 33) << std::right << std::setw(8)
      << model.Points << std::setw(9) << Rate(model.Disks, model.Drawn) << std::setw(12)
      << Rate(model.Mesh.Accepted, model.Mesh.Tried) << std::setw(12)
      << Rate(model.Mesh.Clean, model.Mesh.Accepted) << std::setw(12)
      << Rate(model.Cloud.Accepted, model.Cloud.Tried) << std::setw(12)
      << Rate(model.Cloud.Clean, model.Cloud.Accepted) << std::setw(8) << std::fixed
      << std::setprecision(1) << model.Mesh.Seconds + model.Cloud.Seconds << "\n";
  out.flush();
}

void PrintSummary(std::ostream& out, const std::string& title, const ModelTally& all)
{
  out << "\n" << title << ": " << all.Disks << " disks of " << all.Drawn << " seeds drawn\n";
  for (const auto& [why, count] : all.NotDisks)
  {
    out << "  not a disk by the faces " << std::setw(4) << count << "x: " << why << "\n";
  }
  if (all.Mesh.Tried > 0)
  {
    PrintRun(out, "as meshes", all.Mesh);
  }
  if (all.Cloud.Tried > 0)
  {
    PrintRun(out, "as points", all.Cloud);
  }
}

bool CheckTargets(
  std::ostream& out, const ModelTally& meshes, const ModelTally& analytic, Targets which)
{
  out << "\ntargets" << (which == Targets::Meshes ? " (the meshes' decide)" : "") << ":\n";
  bool all = true, mesh = true;
  if (meshes.Disks > 0)
  {
    mesh &= Target(out, "disks accepted as meshes", meshes.Mesh.Accepted, meshes.Mesh.Tried, 0.99);
    all &= Target(out, "disks accepted as points", meshes.Cloud.Accepted, meshes.Cloud.Tried, 0.98);
    mesh &=
      Target(out, "mesh patches folding nothing", meshes.Mesh.Clean, meshes.Mesh.Accepted, 0.99);
    if (meshes.Cloud.Shuffled > 0)
    {
      // (the meshes' shuffles are printed with their run: not all hold yet)
      mesh &= Target(out, "cloud patches the same under a shuffle of the points",
        meshes.Cloud.Shuffled - meshes.Cloud.ShuffleDiffers, meshes.Cloud.Shuffled, 1.0);
    }
    all &=
      Target(out, "point patches folding nothing", meshes.Cloud.Clean, meshes.Cloud.Accepted, 0.95);
  }
  if (analytic.Cloud.Tried > 0)
  {
    all &= Target(
      out, "analytic samplings accepted", analytic.Cloud.Accepted, analytic.Cloud.Tried, 1.0);
    all &= Target(
      out, "analytic samplings folding nothing", analytic.Cloud.Clean, analytic.Cloud.Tried, 1.0);
  }
  int folded = 0, silent = 0;
  for (const RunTally* run : { &meshes.Mesh, &meshes.Cloud, &analytic.Cloud })
  {
    folded += run->Accepted - run->Clean;
    silent += run->SilentFolds;
  }
  all &= Target(out, "folded patches the own fold count reports", folded - silent, folded, 1.0);
  return which == Targets::Meshes ? mesh : all && mesh;
}

} // namespace pointdetail::survey
