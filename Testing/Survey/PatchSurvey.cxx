// PointDetail patch survey: random patches over models the stages were not tuned on, judged by
// the models' own faces and the samplings' true parameters. Prints, per model and overall, the
// disks found, accepted, clean (no ground-truth face folded in UV) and the refusals' reasons;
// with --check, fails unless the targets hold.
//
//   PointDetailPatchSurvey                      every CGAL mesh, ../shared/data, 20k and 200k
//   samplings PointDetailPatchSurvey --slice --no-analytic --check meshes   the slice ctest runs
#include "SurveyReport.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <random>
#include <vector>

using namespace pointdetail;
using namespace pointdetail::survey;

namespace
{

struct SurveyOptions
{
  std::string CgalData = POINTDETAIL_SURVEY_CGAL_MESHES;
  std::string SharedData = POINTDETAIL_SHARED_DATA_DIR;
  int Seeds = 12;
  double Radius = 0.1;      // of the diagonal
  int MinimumVertices = 30; // a disk of fewer says nothing about a sampled surface
  std::vector<std::string> Only;
  bool Slice = false;
  bool Meshes = true;
  bool Analytic = true;
  bool Large = false;
  bool Verbose = false;
  bool Shuffle = false; // each patch again with the points in another order
  std::string Check;    // "all" or "meshes": fail unless those targets hold
  std::string Dump;     // a directory for the folded and refused patches, or none
};

// Parameters of one patch agree under a shuffle of the points to this (the unit square's side)
constexpr double ShuffleTolerance = 1e-9;

// a permutation of 0..n-1 drawn from `state` (the points' order for a shuffled run)
std::vector<Index> Shuffled(std::size_t n, std::uint64_t state)
{
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), Index(0));
  std::shuffle(order.begin(), order.end(), std::mt19937_64(state));
  return order;
}

// `directory`/`model`-`seed`, the model's name made a file name (cgal/elephant -> cgal-elephant;
// an analytic sampling, seed -1, by its name alone)
std::string DumpName(const std::string& directory, const std::string& model, Index seed)
{
  std::string name = model;
  for (char& c : name)
  {
    c = std::isalnum(static_cast<unsigned char>(c)) || c == '.' ? c : '-';
  }
  return directory + "/" + name + (seed >= 0 ? "-" + std::to_string(seed) : std::string());
}

// the models of the slice ctest runs: a few thousand vertices each, of every kind (smooth,
// mechanical, thin parts, scans with holes), none of them ones the stages were tuned on
const std::vector<std::string> SliceModels = { "cgal/elephant", "cgal/femur", "cgal/mushroom",
  "cgal/knot1", "cgal/fandisk", "cgal/bones", "cgal/holes", "cgal/lion-head" };

std::uint64_t NameHash(const std::string& name) // FNV-1a
{
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : name)
  {
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  return h;
}

bool Wanted(const SurveyOptions& options, const std::string& name)
{
  const auto& list = options.Only.empty() && options.Slice ? SliceModels : options.Only;
  return list.empty() || std::any_of(list.begin(), list.end(), [&](const std::string& s) {
    return name.find(s) != std::string::npos;
  });
}

void PrintTrial(const std::string& what, const TrialOutcome& outcome)
{
  std::cout << "    " << what << ": ";
  if (outcome.Accepted)
  {
    std::cout << outcome.PatchPoints << " points, " << outcome.Folds.Folded << " of "
              << outcome.Folds.Checked << " faces folded (own count " << outcome.OwnFolds << ")\n";
    if (!outcome.Warnings.empty() && outcome.Folds.Folded > 0)
    {
      std::cout << "      warned: " << outcome.Warnings << "\n";
    }
  }
  else
  {
    std::cout << "refused: " << outcome.Refusal << "\n";
    if (!outcome.Warnings.empty())
    {
      std::cout << "      warned: " << outcome.Warnings << "\n";
    }
  }
}

// seeds at random vertices whose geodesic disks are disks by the faces at R and 1.25 R, each
// run as a mesh and as points
ModelTally SurveyMesh(const SurveyModel& model, const SurveyOptions& options)
{
  ModelTally tally;
  tally.Name = model.Name;
  tally.Points = static_cast<Index>(model.Truth.Points.size());
  const std::string broken = NonManifoldReason(model.Truth);
  if (!broken.empty())
  {
    tally.NotDisks["model not manifold: " + broken] = 1;
    return tally;
  }
  Eigen::AlignedBox3d box;
  for (const auto& p : model.Truth.Points)
  {
    box.extend(p);
  }
  const double radius = options.Radius * box.diagonal().norm();
  std::vector<Index> used;
  for (const auto& f : model.Truth.Faces)
  {
    used.insert(used.end(), f.begin(), f.end());
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::uint64_t state = NameHash(model.Name);
  for (int draw = 0; draw < 3 * options.Seeds && tally.Disks < options.Seeds; ++draw)
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const Index seed = used[static_cast<std::size_t>((state >> 33) % used.size())];
    ++tally.Drawn;
    const auto distance = EdgeGeodesics(model.Truth, seed);
    const DiskVerdict at = CheckDisk(FacesWithin(model.Truth, distance, radius));
    const DiskVerdict beyond = CheckDisk(FacesWithin(model.Truth, distance, 1.25 * radius));
    if (!at.Disk || !beyond.Disk || at.Vertices < options.MinimumVertices)
    {
      ++tally.NotDisks[!at.Disk ? at.Why
          : !beyond.Disk        ? "at 1.25 R: " + beyond.Why
                                : "fewer than the minimum vertices"];
      continue;
    }
    ++tally.Disks;
    const Vector3& position = model.Truth.Points[static_cast<std::size_t>(seed)];
    const std::string dump =
      options.Dump.empty() ? std::string() : DumpName(options.Dump, model.Name, seed);
    const TrialOutcome mesh =
      RunTrial(model, true, position, radius, dump.empty() ? dump : dump + "-mesh");
    const TrialOutcome cloud =
      RunTrial(model, false, position, radius, dump.empty() ? dump : dump + "-points");
    tally.Mesh.Add(mesh);
    tally.Cloud.Add(cloud);
    std::string meshDifference, difference;
    if (options.Shuffle)
    {
      const std::vector<Index> order = Shuffled(model.Truth.Points.size(), state);
      meshDifference = OutcomeDifference(
        mesh, RunTrial(model, true, position, radius, {}, &order), ShuffleTolerance);
      difference = OutcomeDifference(
        cloud, RunTrial(model, false, position, radius, {}, &order), ShuffleTolerance);
      ++tally.Mesh.Shuffled;
      ++tally.Cloud.Shuffled;
      tally.Mesh.ShuffleDiffers += meshDifference.empty() ? 0 : 1;
      tally.Cloud.ShuffleDiffers += difference.empty() ? 0 : 1;
    }
    if (options.Verbose)
    {
      std::cout << "  seed " << seed << " (" << position.transpose() << "), " << at.Vertices
                << " vertices\n";
      PrintTrial("mesh", mesh);
      PrintTrial("points", cloud);
      if (!meshDifference.empty())
      {
        std::cout << "    mesh shuffled: " << meshDifference << "\n";
      }
      if (!difference.empty())
      {
        std::cout << "    points shuffled: " << difference << "\n";
      }
    }
  }
  return tally;
}

ModelTally SurveyAnalytic(const SurveyModel& model, const SurveyOptions& options)
{
  ModelTally tally;
  tally.Name = model.Name;
  tally.Points = static_cast<Index>(model.Truth.Points.size());
  tally.Drawn = tally.Disks = 1;
  const TrialOutcome cloud = RunTrial(model, false, model.Seed, model.Radius,
    options.Dump.empty() ? std::string() : DumpName(options.Dump, model.Name, -1) + "-points");
  tally.Cloud.Add(cloud);
  if (options.Verbose)
  {
    PrintTrial(model.Name, cloud);
  }
  return tally;
}

} // namespace

int main(int argc, char** argv)
{
  SurveyOptions options;
  CLI::App app{
    "PointDetail patch survey: random patches over models the stages were not tuned on, judged by "
    "their own faces and true parameters"
  };
  app.add_option(
    "--cgal-data", options.CgalData, "directory of CGAL's sample meshes (package libcgal-demo)");
  app.add_option("--shared-data", options.SharedData, "directory of ../shared/data");
  app.add_option("--seeds", options.Seeds, "disks per mesh")->check(CLI::Range(1, 1000));
  app.add_option("--radius", options.Radius, "geodesic radius, a fraction of the diagonal")
    ->check(CLI::Range(0.001, 1.0));
  app.add_option("--only", options.Only, "models whose names contain one of these");
  app.add_flag("--slice", options.Slice,
    "the small, fast slice: a few meshes, 4 disks each, the 20k samplings");
  app.add_flag("!--no-meshes", options.Meshes, "leave out the meshes");
  app.add_flag("!--no-analytic", options.Analytic, "leave out the analytic samplings");
  app.add_flag("--large", options.Large, "also a 2M-point random height field");
  app.add_flag("--verbose", options.Verbose, "every patch");
  app.add_flag("--shuffle", options.Shuffle,
    "each patch again with the points in another order, which must give the same patch and UV");
  app.add_option("--dump", options.Dump,
    "directory to write every folded or refused patch into (VTK XML, the ground truth's faces with "
    "cell data Folded)");
  app
    .add_option(
      "--check", options.Check, "fail unless the targets hold: all of them, or the meshes' own")
    ->check(CLI::IsMember({ "all", "meshes" }));
  CLI11_PARSE(app, argc, argv);
  if (!options.Dump.empty())
  {
    std::error_code failed;
    std::filesystem::create_directories(options.Dump, failed);
    if (failed)
    {
      std::cerr << "cannot make the directory " << options.Dump << ": " << failed.message() << "\n";
      return 1;
    }
  }
  if (options.Slice)
  {
    options.Seeds = std::min(options.Seeds, 4);
  }

  ModelTally meshes, analytic;
  meshes.Name = "meshes";
  analytic.Name = "analytic";
  PrintHeader(std::cout);
  if (options.Meshes)
  {
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto& f : MeshFiles(options.CgalData, ".off"))
    {
      files.emplace_back(f, "cgal");
    }
    for (const auto& f : MeshFiles(options.SharedData, ".obj"))
    {
      files.emplace_back(f, "shared");
    }
    if (files.empty())
    {
      std::cerr << "no meshes in " << options.CgalData << " or " << options.SharedData << "\n";
      return 2;
    }
    for (const auto& [file, prefix] : files)
    {
      std::string error;
      const auto model = LoadMeshModel(file, prefix, error);
      if (!model || !Wanted(options, model->Name))
      {
        continue;
      }
      const ModelTally tally = SurveyMesh(*model, options);
      PrintModel(std::cout, tally);
      meshes.Merge(tally);
    }
  }
  if (options.Analytic)
  {
    std::vector<Index> counts{ 20000 };
    if (!options.Slice)
    {
      counts.push_back(200000);
    }
    for (const Index count : counts)
    {
      for (const auto& [surface, sampling] : AnalyticCases())
      {
        const ModelTally tally = SurveyAnalytic(SampleAnalytic(surface, sampling, count), options);
        PrintModel(std::cout, tally);
        analytic.Merge(tally);
      }
    }
    if (options.Large)
    {
      const ModelTally tally = SurveyAnalytic(
        SampleAnalytic(AnalyticSurface::HeightField, Sampling::Random, 2000000), options);
      PrintModel(std::cout, tally);
      analytic.Merge(tally);
    }
  }
  PrintSummary(std::cout,
    "meshes (seeds whose geodesic disk of " + std::to_string(options.Radius) +
      " of the diagonal is a disk by the faces)",
    meshes);
  PrintSummary(std::cout,
    "analytic samplings (judged on the Delaunay triangulation of the true parameters)", analytic);
  const bool holds = CheckTargets(
    std::cout, meshes, analytic, options.Check == "meshes" ? Targets::Meshes : Targets::All);
  return !options.Check.empty() && !holds ? 1 : 0;
}
