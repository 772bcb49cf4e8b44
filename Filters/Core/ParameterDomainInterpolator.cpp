#include "ParameterDomainInterpolator.h"

#include "DelaunayTriangulation2.h"
#include "Error.h"

namespace pointdetail
{

struct ParameterDomainInterpolator::Triangulation
{
  DelaunayTriangulation2 Mesh;
};

ParameterDomainInterpolator::ParameterDomainInterpolator(const Points2& uv)
  : Impl(std::make_unique<Triangulation>())
{
  if (uv.empty())
  {
    throw Error("nothing to interpolate from: no parameters");
  }
  TriangulateParameters(uv, this->Impl->Mesh);
}

ParameterDomainInterpolator::~ParameterDomainInterpolator() = default;

void ParameterDomainInterpolator::Weights(
  const Vector2& uv, std::array<Index, 3>& sites, std::array<double, 3>& weights) const
{
  const DelaunayTriangulation2& mesh = this->Impl->Mesh;
  const DelaunayKernel::Point_2 q(uv.x(), uv.y());
  DelaunayTriangulation2::Locate_type type;
  int li;
  const DelaunayTriangulation2::Face_handle face = mesh.locate(q, type, li);
  if (type == DelaunayTriangulation2::FACE || type == DelaunayTriangulation2::EDGE || type == DelaunayTriangulation2::VERTEX)
  {
    if (!mesh.is_infinite(face))
    {
      Vector2 p[3];
      for (int k = 0; k < 3; ++k)
      {
        p[k] = Vector2(face->vertex(k)->point().x(), face->vertex(k)->point().y());
        sites[k] = face->vertex(k)->info();
      }
      const auto cross = [](const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); };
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
  return weights[0] * values[sites[0]] + weights[1] * values[sites[1]] + weights[2] * values[sites[2]];
}

} // namespace pointdetail
