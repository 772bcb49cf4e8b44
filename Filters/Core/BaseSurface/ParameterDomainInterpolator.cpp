#include "ParameterDomainInterpolator.h"

#include "DelaunayTriangulation2.h"
#include "Error.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>

namespace pointdetail
{

struct ParameterDomainInterpolator::Triangulation
{
  DelaunayTriangulation2 Mesh;
  std::uint64_t Generation = 0; // tells this triangulation's faces from another's
};

namespace
{
std::atomic<std::uint64_t> Generations{ 0 };

// Where the last query of this thread ended, for the last few interpolators it used: queries
// come in runs of nearby parameters (a patch's points in order), and a walk from there takes a
// few steps where one from an arbitrary face crosses the whole triangulation.
struct LastFace
{
  std::uint64_t Generation = 0;
  DelaunayTriangulation2::Face_handle Face;
};
thread_local std::array<LastFace, 4> Last;

LastFace& LastOf(std::uint64_t generation)
{
  for (auto& last : Last)
  {
    if (last.Generation == generation)
    {
      return last;
    }
  }
  // a new one takes the slot of the oldest generation
  return *std::min_element(Last.begin(), Last.end(),
    [](const LastFace& a, const LastFace& b) { return a.Generation < b.Generation; });
}
} // namespace

ParameterDomainInterpolator::ParameterDomainInterpolator(const Points2& uv)
  : Impl(std::make_unique<Triangulation>())
{
  if (uv.empty())
  {
    throw Error("nothing to interpolate from: no parameters");
  }
  TriangulateParameters(uv, this->Impl->Mesh);
  this->Impl->Generation = ++Generations;
}

ParameterDomainInterpolator::~ParameterDomainInterpolator() = default;

void ParameterDomainInterpolator::Weights(
  const Vector2& uv, std::array<Index, 3>& sites, std::array<double, 3>& weights) const
{
  const DelaunayTriangulation2& mesh = this->Impl->Mesh;
  const DelaunayKernel::Point_2 q(uv.x(), uv.y());
  DelaunayTriangulation2::Locate_type type;
  int li;
  LastFace& last = LastOf(this->Impl->Generation);
  const DelaunayTriangulation2::Face_handle hint =
    last.Generation == this->Impl->Generation ? last.Face : DelaunayTriangulation2::Face_handle();
  const DelaunayTriangulation2::Face_handle face = mesh.locate(q, type, li, hint);
  last = { this->Impl->Generation, face };
  if (type == DelaunayTriangulation2::FACE || type == DelaunayTriangulation2::EDGE ||
    type == DelaunayTriangulation2::VERTEX)
  {
    if (!mesh.is_infinite(face))
    {
      Vector2 p[3];
      for (int k = 0; k < 3; ++k)
      {
        p[k] = Vector2(face->vertex(k)->point().x(), face->vertex(k)->point().y());
        sites[k] = face->vertex(k)->info();
      }
      const auto cross = [](const Vector2& a, const Vector2& b) {
        return a.x() * b.y() - a.y() * b.x();
      };
      const double area = cross(p[1] - p[0], p[2] - p[0]);
      if (area != 0.0)
      {
        weights[0] = cross(p[1] - uv, p[2] - uv) / area;
        weights[1] = cross(p[2] - uv, p[0] - uv) / area;
        weights[2] = 1.0 - weights[0] - weights[1];
        for (double& w : weights)
        {
          w = std::max(0.0, w); // rounding on edges
        }
        const double total = weights[0] + weights[1] + weights[2];
        for (double& w : weights)
        {
          w /= total;
        }
        return;
      }
    }
  }
  // outside the convex hull, or a degenerate triangulation: the nearest site
  const auto vertex = mesh.nearest_vertex(q);
  sites = { vertex->info(), vertex->info(), vertex->info() };
  weights = { 1.0, 0.0, 0.0 };
}

Vector3 ParameterDomainInterpolator::Interpolate(const Points3& values, const Vector2& uv) const
{
  std::array<Index, 3> sites;
  std::array<double, 3> weights;
  this->Weights(uv, sites, weights);
  return weights[0] * values[sites[0]] + weights[1] * values[sites[1]] +
    weights[2] * values[sites[2]];
}

} // namespace pointdetail
