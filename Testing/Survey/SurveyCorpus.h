// PointDetail patch survey: the models it draws patches from.
//
// Meshes (CGAL's sample data, ../shared/data) are surveyed as meshes and as their bare points,
// with their own faces as the ground truth. Analytic surfaces are sampled the ways scans are
// (uniform random points with their gaps and clumps, a 10:1 density change, noise in the normal
// direction) and surveyed as clouds, with the Delaunay triangulation of their true parameters
// as the ground truth.
#pragma once

#include "SurveyGroundTruth.h"

#include <optional>
#include <string>
#include <vector>

namespace pointdetail::survey
{

struct SurveyModel
{
  std::string Name;   // "cgal/elephant", "shared/homer", "analytic/plane random 20k"
  TriangleMesh Truth; // the model's faces, or the triangulation of the true parameters
  /// Analytic samplings only: the true parameters (for the faces' shape), the one seed and
  /// the patch radius around it, all known to be a disk.
  Points2 TrueParameters;
  Vector3 Seed = Vector3::Zero();
  double Radius = 0.0;
  bool Analytic() const { return !this->TrueParameters.empty(); }
};

/// The .off files of a directory, sorted by name.
std::vector<std::string> MeshFiles(const std::string& directory, const std::string& extension);

/// A mesh file (OFF, OBJ, PLY) with its polygons cut into triangles; nullopt with `error` set
/// when it cannot be read or has no faces.
std::optional<SurveyModel> LoadMeshModel(
  const std::string& path, const std::string& prefix, std::string& error);

enum class Sampling
{
  Random,        // uniform random in area
  DensityChange, // ten times denser on one side of the seed than on the other
  Noisy          // uniform random, moved along the normal by noise of 0.2 of the spacing
};

enum class AnalyticSurface
{
  Plane,
  Cylinder,
  SphereCap,
  Saddle,
  HeightField
};

/// A sampling of `count` points of a surface, drawn from a fixed random sequence.
SurveyModel SampleAnalytic(AnalyticSurface surface, Sampling sampling, Index count);

/// Every surface (but the height field) in every sampling, at each count.
std::vector<std::pair<AnalyticSurface, Sampling>> AnalyticCases();

} // namespace pointdetail::survey
