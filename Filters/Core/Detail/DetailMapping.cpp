#include "DetailMapping.h"

#include "Error.h"
#include "Parallel.h"

#include <Eigen/Dense>

#include <algorithm>

namespace pointdetail
{

DetailMapping::DetailMapping(
  const Points2& uv, const Points3& detail, const Points3& normalCoefficients)
  : UV(uv)
  , Detail(detail)
  , NormalCoefficients(normalCoefficients)
{
  if (uv.size() != detail.size())
  {
    throw Error("the numbers of parameters and detail vectors differ");
  }
  if (!normalCoefficients.empty() && normalCoefficients.size() != uv.size())
  {
    throw Error("the numbers of normal coefficients and points differ");
  }
}

void DetailMapping::MapOne(const BSplineLattice& lattice, std::size_t i, double scale,
  Points3& points, Points3* normals) const
{
  const SurfaceSample sample = lattice.Sample(this->UV[i].x(), this->UV[i].y());
  const Vector3 n = sample.Normal();
  const Vector3& d = this->Detail[i];
  points[i] = sample.Position + scale * (d.x() * sample.Du + d.y() * sample.Dv + d.z() * n);
  if (normals)
  {
    Vector3 normal = n;
    if (!this->NormalCoefficients.empty())
    {
      // the point's normal is a covector of the frame: n_p' = [f'_u f'_v n']^-T c
      Eigen::Matrix3d frame;
      frame << sample.Du, sample.Dv, n;
      const Vector3 carried = frame.transpose().partialPivLu().solve(this->NormalCoefficients[i]);
      if (carried.allFinite() && carried.squaredNorm() > 0.0)
      {
        // a scaled detail gives a surface between the base (w = 0) and the detailed one
        const double w = std::clamp(scale, 0.0, 1.0);
        normal = (1.0 - w) * n + w * carried.normalized();
      }
    }
    const double length = normal.norm();
    (*normals)[i] = length > 0.0 ? Vector3(normal / length) : n;
  }
}

void DetailMapping::Map(
  const BSplineLattice& lattice, double scale, Points3& points, Points3* normals) const
{
  if (!lattice.IsValid())
  {
    throw Error("the base surface lattice is invalid (empty domain or non-finite control points)");
  }
  points.resize(this->UV.size());
  if (normals)
  {
    normals->resize(this->UV.size());
  }
  ParallelFor(0, this->UV.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      this->MapOne(lattice, i, scale, points, normals);
    }
  });
}

void DetailMapping::BuildBuckets(const BSplineLattice& lattice)
{
  const int m = lattice.SpansU();
  const int n = lattice.SpansV();
  if (m == this->BucketSpansU && n == this->BucketSpansV && lattice.Bounds() == this->BucketBounds)
  {
    return;
  }
  this->BucketSpansU = m;
  this->BucketSpansV = n;
  this->BucketBounds = lattice.Bounds();
  std::vector<Index> spanOf(this->UV.size());
  this->BucketOffsets.assign(static_cast<std::size_t>(m) * n + 1, 0);
  for (std::size_t i = 0; i < this->UV.size(); ++i)
  {
    const LatticeSpan span = lattice.Locate(this->UV[i].x(), this->UV[i].y());
    spanOf[i] = span.I + static_cast<Index>(span.J) * m;
    this->BucketOffsets[spanOf[i] + 1]++;
  }
  for (std::size_t k = 1; k < this->BucketOffsets.size(); ++k)
  {
    this->BucketOffsets[k] += this->BucketOffsets[k - 1];
  }
  this->BucketPoints.resize(this->UV.size());
  std::vector<Index> fill(this->BucketOffsets.begin(), this->BucketOffsets.end() - 1);
  for (std::size_t i = 0; i < this->UV.size(); ++i)
  {
    this->BucketPoints[fill[spanOf[i]]++] = static_cast<Index>(i);
  }
}

std::size_t DetailMapping::Update(const BSplineLattice& previous, const BSplineLattice& current,
  double scale, Points3& points, Points3* normals, std::vector<Index>* updatedPoints)
{
  if (!previous.SameShape(current))
  {
    throw Error("an incremental mapping needs lattices of the same shape");
  }
  std::vector<int> changed;
  for (std::size_t c = 0; c < current.Size(); ++c)
  {
    if (previous.Points()[c] != current.Points()[c])
    {
      changed.push_back(static_cast<int>(c));
    }
  }
  return this->UpdateControlPoints(current, changed, scale, points, normals, updatedPoints);
}

std::size_t DetailMapping::UpdateControlPoints(const BSplineLattice& current,
  const std::vector<int>& changed, double scale, Points3& points, Points3* normals,
  std::vector<Index>* updatedPoints)
{
  if (!current.IsValid())
  {
    throw Error("the base surface lattice is invalid (empty domain or non-finite control points)");
  }
  if (points.size() != this->UV.size() || (normals && normals->size() != this->UV.size()))
  {
    throw Error("an incremental mapping needs the output of a previous full mapping");
  }
  this->BuildBuckets(current);
  const int m = current.SpansU();
  const int n = current.SpansV();
  const int nu = current.SizeU();
  // span (I,J) uses control points (I..I+3, J..J+3) in storage indices
  std::vector<char> affected(static_cast<std::size_t>(m) * n, 0);
  for (int c : changed)
  {
    const int a = c % nu;
    const int b = c / nu;
    for (int J = std::max(0, b - 3); J <= std::min(n - 1, b); ++J)
    {
      for (int I = std::max(0, a - 3); I <= std::min(m - 1, a); ++I)
      {
        affected[I + static_cast<std::size_t>(J) * m] = 1;
      }
    }
  }
  std::vector<Index> spans;
  for (std::size_t k = 0; k < affected.size(); ++k)
  {
    if (affected[k])
    {
      spans.push_back(static_cast<Index>(k));
    }
  }
  std::size_t updated = 0;
  if (updatedPoints)
  {
    updatedPoints->clear();
  }
  for (Index k : spans)
  {
    updated += static_cast<std::size_t>(this->BucketOffsets[k + 1] - this->BucketOffsets[k]);
    if (updatedPoints)
    {
      updatedPoints->insert(updatedPoints->end(),
        this->BucketPoints.begin() + this->BucketOffsets[k],
        this->BucketPoints.begin() + this->BucketOffsets[k + 1]);
    }
  }
  ParallelFor(
    0, spans.size(),
    [&](std::size_t begin, std::size_t end) {
      for (std::size_t s = begin; s < end; ++s)
      {
        const Index k = spans[s];
        for (Index e = this->BucketOffsets[k]; e < this->BucketOffsets[k + 1]; ++e)
        {
          this->MapOne(
            current, static_cast<std::size_t>(this->BucketPoints[e]), scale, points, normals);
        }
      }
    },
    4);
  return updated;
}

} // namespace pointdetail
