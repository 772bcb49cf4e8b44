#include "SurveyCorpus.h"

#include "DelaunayTriangulation2.h"
#include "PointSetIO.h"

#include <vtkCellArray.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

namespace pointdetail::survey
{
namespace
{

// A fixed pseudo-random sequence (SplitMix64): the same samplings on every platform, unlike the
// standard library's distributions.
class Sequence
{
public:
  explicit Sequence(std::uint64_t seed)
    : State(seed)
  {
  }
  double Uniform() // in [0, 1)
  {
    std::uint64_t z = (this->State += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  double Normal() // Box-Muller
  {
    const double a = 1.0 - this->Uniform(), b = this->Uniform();
    return std::sqrt(-2.0 * std::log(a)) * std::cos(2.0 * M_PI * b);
  }

private:
  std::uint64_t State;
};

struct SurfacePoint
{
  Vector3 Position;
  Vector3 Normal;
  Vector2 Parameter; // true parameters, isometric where the surface is developable
};

struct SurfaceShape
{
  const char* Name;
  double Area;
  double Radius; // of the surveyed patch around Seed
  Vector2 Seed;
};

SurfaceShape ShapeOf(AnalyticSurface surface)
{
  switch (surface)
  {
    case AnalyticSurface::Plane:
      return { "plane", 4.0, 0.6, { 0.0, 0.0 } };
    case AnalyticSurface::Cylinder:
      return { "cylinder", 6.0 * M_PI, 0.8, { M_PI, 0.0 } };
    case AnalyticSurface::SphereCap:
      return { "sphere cap", M_PI, 0.6, { 0.0, 0.0 } };
    case AnalyticSurface::Saddle:
      return { "saddle", 4.6, 0.6, { 0.0, 0.0 } };
    case AnalyticSurface::HeightField:
      return { "height field", 4.2, 0.6, { 0.0, 0.0 } };
  }
  return { "", 0.0, 0.0, { 0.0, 0.0 } };
}

// a point uniform in area (up to the saddle's and the height field's mild stretch)
SurfacePoint Draw(AnalyticSurface surface, Sequence& random)
{
  const double a = random.Uniform(), b = random.Uniform();
  switch (surface)
  {
    case AnalyticSurface::Plane:
    {
      const Vector2 p(2 * a - 1, 2 * b - 1);
      return { { p.x(), p.y(), 0.0 }, Vector3::UnitZ(), p };
    }
    case AnalyticSurface::Cylinder:
    {
      const double angle = 2 * M_PI * a, z = 3 * b - 1.5;
      const Vector3 out(std::cos(angle), std::sin(angle), 0.0);
      return { out + Vector3(0, 0, z), out, { angle, z } };
    }
    case AnalyticSurface::SphereCap: // to 60 degrees from the pole
    {
      const double z = 0.5 + 0.5 * a, angle = 2 * M_PI * b, r = std::sqrt(1 - z * z);
      const Vector3 p(r * std::cos(angle), r * std::sin(angle), z);
      return { p, p, { p.x(), p.y() } };
    }
    case AnalyticSurface::Saddle:
    {
      const double x = 2 * a - 1, y = 2 * b - 1;
      return { { x, y, 0.5 * (x * x - y * y) }, Vector3(-x, y, 1).normalized(), { x, y } };
    }
    case AnalyticSurface::HeightField:
    {
      const double x = 2 * a - 1, y = 2 * b - 1;
      const double z = 0.15 * std::sin(2 * x) * std::cos(3 * y);
      const Vector3 n(
        -0.3 * std::cos(2 * x) * std::cos(3 * y), 0.45 * std::sin(2 * x) * std::sin(3 * y), 1);
      return { { x, y, z }, n.normalized(), { x, y } };
    }
  }
  return {};
}

const char* SamplingName(Sampling sampling)
{
  switch (sampling)
  {
    case Sampling::Random:
      return "random";
    case Sampling::DensityChange:
      return "density 10:1";
    case Sampling::Noisy:
      return "noise 0.2";
  }
  return "";
}

std::string CountName(Index count)
{
  return count >= 1000000 ? std::to_string(count / 1000000) + "M"
                          : std::to_string(count / 1000) + "k";
}

} // namespace

std::vector<std::string> MeshFiles(const std::string& directory, const std::string& extension)
{
  std::vector<std::string> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error))
  {
    if (entry.path().extension() == extension)
    {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::optional<SurveyModel> LoadMeshModel(
  const std::string& path, const std::string& prefix, std::string& error)
{
  auto data = io::ReadPointSet(path, error);
  if (!data)
  {
    return std::nullopt;
  }
  SurveyModel model;
  model.Name = prefix + "/" + std::filesystem::path(path).stem().string();
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    model.Truth.Points.emplace_back(p[0], p[1], p[2]);
  }
  vtkCellArray* polys = data->GetPolys();
  polys->InitTraversal();
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  while (polys->GetNextCell(n, ids))
  {
    for (vtkIdType k = 1; k + 1 < n; ++k) // a fan from the first corner
    {
      model.Truth.Faces.push_back({ ids[0], ids[k], ids[k + 1] });
    }
  }
  if (model.Truth.Faces.empty())
  {
    error = path + " has no faces";
    return std::nullopt;
  }
  return model;
}

SurveyModel SampleAnalytic(AnalyticSurface surface, Sampling sampling, Index count)
{
  const SurfaceShape shape = ShapeOf(surface);
  SurveyModel model;
  model.Name =
    std::string("analytic/") + shape.Name + " " + SamplingName(sampling) + " " + CountName(count);
  Sequence random(0x5eed0000u + 97u * static_cast<std::uint64_t>(surface) +
    static_cast<std::uint64_t>(sampling) + static_cast<std::uint64_t>(count));
  const double spacing = std::sqrt(shape.Area / static_cast<double>(count));
  while (static_cast<Index>(model.Truth.Points.size()) < count)
  {
    SurfacePoint s = Draw(surface, random);
    if (sampling == Sampling::DensityChange && s.Parameter.x() > shape.Seed.x() &&
      random.Uniform() >= 0.1)
    {
      continue; // the far side keeps a tenth
    }
    if (sampling == Sampling::Noisy)
    {
      s.Position += 0.2 * spacing * random.Normal() * s.Normal;
    }
    model.Truth.Points.push_back(s.Position);
    model.TrueParameters.push_back(s.Parameter);
  }
  DelaunayTriangulation2 triangulation;
  TriangulateParameters(model.TrueParameters, triangulation);
  for (auto f = triangulation.finite_faces_begin(); f != triangulation.finite_faces_end(); ++f)
  {
    model.Truth.Faces.push_back(
      { f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info() });
  }
  const SurfacePoint seed = [&] {
    switch (surface)
    {
      case AnalyticSurface::Cylinder:
        return SurfacePoint{ { -1.0, 0.0, 0.0 }, {}, {} };
      case AnalyticSurface::SphereCap:
        return SurfacePoint{ { 0.0, 0.0, 1.0 }, {}, {} };
      default:
        return SurfacePoint{ Vector3::Zero(), {}, {} };
    }
  }();
  model.Seed = seed.Position;
  model.Radius = shape.Radius;
  return model;
}

std::vector<std::pair<AnalyticSurface, Sampling>> AnalyticCases()
{
  std::vector<std::pair<AnalyticSurface, Sampling>> cases;
  for (const auto surface : { AnalyticSurface::Plane, AnalyticSurface::Cylinder,
         AnalyticSurface::SphereCap, AnalyticSurface::Saddle })
  {
    for (const auto sampling : { Sampling::Random, Sampling::DensityChange, Sampling::Noisy })
    {
      cases.emplace_back(surface, sampling);
    }
  }
  return cases;
}

} // namespace pointdetail::survey
