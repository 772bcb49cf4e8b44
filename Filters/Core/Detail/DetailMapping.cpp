#include "DetailMapping.h"

#include "Error.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>

namespace pointdetail
{

DetailMapping::DetailMapping(PointsView2 uv, PointsView3 detail, PointsView3 normalCoefficients)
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

namespace
{
MappingOutput OutputOf(std::size_t n, Points3& points, Points3* normals)
{
  points.resize(n);
  if (normals)
  {
    normals->resize(n);
  }
  return { points.empty() ? nullptr : points.data()->data(),
    normals && !normals->empty() ? normals->data()->data() : nullptr, nullptr };
}

// The points of one block in columns (structure of arrays), so that the per-point arithmetic
// after the lattice samples (a cross product, two square roots and divisions, the normal's
// covector) runs two points to an instruction: it costs three times the samples otherwise.
constexpr std::size_t Block = 64;

struct BlockColumns
{
  double P[3][Block], U[3][Block], V[3][Block]; // the base surface and its tangents
  double D[3][Block], C[3][Block];              // the detail, the normal's coefficients
  double X[3][Block], N[3][Block];              // the mapped point and normal
};

inline void Cross(const double a[3][Block], const double b[3][Block], std::size_t k, double out[3])
{
  out[0] = a[1][k] * b[2][k] - a[2][k] * b[1][k];
  out[1] = a[2][k] * b[0][k] - a[0][k] * b[2][k];
  out[2] = a[0][k] * b[1][k] - a[1][k] * b[0][k];
}

// p' = f + w (r f_u + s f_v + t n), and the normal carried as a covector of the frame:
// n_p' = [f_u f_v n]^-T c, whose columns are the dual basis (f_v x n, n x f_u, f_u x f_v) /
// |f_u x f_v| (only its direction is wanted: it is taken times |f_u x f_v|^2); a scaled detail
// gives a surface between the base (w = 0) and the detailed one. A square root and a division
// cost more than the rest together: each variant takes only those it needs.
template <bool Carry, bool Blend>
void MapColumns(BlockColumns& b, std::size_t count, double scale)
{
  const double tiny = 1e-300; // a degenerate frame: n = 0, and the base's normal stands
  const double w = std::clamp(scale, 0.0, 1.0);
  for (std::size_t k = 0; k < count; ++k)
  {
    double axb[3];
    Cross(b.U, b.V, k, axb);
    const double area2 = axb[0] * axb[0] + axb[1] * axb[1] + axb[2] * axb[2];
    double inverseArea = 0.0, inverseCarried = 0.0, carried[3] = { 0, 0, 0 };
    if constexpr (Carry)
    {
      double vxa[3], axu[3];
      for (int c = 0; c < 3; ++c)
      {
        const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
        vxa[c] = b.V[c1][k] * axb[c2] - b.V[c2][k] * axb[c1];
        axu[c] = axb[c1] * b.U[c2][k] - axb[c2] * b.U[c1][k];
      }
      const double area = std::sqrt(area2 > tiny ? area2 : tiny);
      double carried2 = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        carried[c] = b.C[0][k] * vxa[c] + b.C[1][k] * axu[c] + b.C[2][k] * area * axb[c];
        carried2 += carried[c] * carried[c];
      }
      // both inverses from one division (each factor at least 1e-150: no underflow)
      const double length = std::sqrt(carried2 > tiny ? carried2 : tiny);
      const double q = 1.0 / (area * length);
      inverseArea = length * q;
      inverseCarried = ((carried2 > 0.0) & (area2 > 0.0)) ? area * q : 0.0;
    }
    else
    {
      inverseArea = 1.0 / std::sqrt(area2 > tiny ? area2 : tiny);
    }
    double n[3];
    for (int c = 0; c < 3; ++c)
    {
      n[c] = inverseArea * axb[c];
      b.X[c][k] =
        b.P[c][k] + scale * (b.D[0][k] * b.U[c][k] + b.D[1][k] * b.V[c][k] + b.D[2][k] * n[c]);
    }
    if constexpr (!Carry)
    {
      for (int c = 0; c < 3; ++c)
      {
        b.N[c][k] = n[c];
      }
      continue;
    }
    // no carried normal (a degenerate frame or coefficients): the base's
    const bool carries = inverseCarried > 0.0;
    double normal[3], length2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      normal[c] = carries ? (1.0 - w) * n[c] + w * inverseCarried * carried[c] : n[c];
      length2 += normal[c] * normal[c];
    }
    double inverseLength = 1.0; // at w = 1 a unit vector to rounding
    if constexpr (Blend)
    {
      inverseLength = carries ? 1.0 / std::sqrt(length2 > tiny ? length2 : tiny) : 1.0;
    }
    for (int c = 0; c < 3; ++c)
    {
      b.N[c][k] = inverseLength * normal[c];
    }
  }
}

void MapColumns(BlockColumns& b, std::size_t count, double scale, bool carry)
{
  const bool blend = scale > 0.0 && scale < 1.0;
  if (!carry)
  {
    MapColumns<false, false>(b, count, scale);
  }
  else if (blend)
  {
    MapColumns<true, true>(b, count, scale);
  }
  else
  {
    MapColumns<true, false>(b, count, scale);
  }
}
} // namespace

void DetailMapping::MapPoints(const BSplineLattice& lattice, const Index* indices,
  std::size_t first, std::size_t count, double scale, const MappingOutput& output) const
{
  const bool normals = output.Normals || output.FloatNormals;
  const bool carry = normals && !this->NormalCoefficients.empty() && scale > 0.0;
  BlockColumns b;
  for (std::size_t start = 0; start < count; start += Block)
  {
    const std::size_t m = std::min(Block, count - start);
    auto pointOf = [&](std::size_t k) {
      return indices ? static_cast<std::size_t>(indices[start + k]) : first + start + k;
    };
    for (std::size_t k = 0; k < m; ++k)
    {
      const std::size_t i = pointOf(k);
      const auto uv = this->UV[i];
      const SurfaceSample sample = lattice.Sample(uv.x(), uv.y());
      const auto d = this->Detail[i];
      for (int c = 0; c < 3; ++c)
      {
        b.P[c][k] = sample.Position[c];
        b.U[c][k] = sample.Du[c];
        b.V[c][k] = sample.Dv[c];
        b.D[c][k] = d[c];
        b.C[c][k] = carry ? this->NormalCoefficients[i][c] : 0.0;
      }
    }
    MapColumns(b, m, scale, carry);
    for (std::size_t k = 0; k < m; ++k)
    {
      const std::size_t i = pointOf(k);
      for (int c = 0; c < 3; ++c)
      {
        output.Points[3 * i + c] = b.X[c][k];
        if (output.Normals)
        {
          output.Normals[3 * i + c] = b.N[c][k];
        }
        else if (output.FloatNormals)
        {
          output.FloatNormals[3 * i + c] = static_cast<float>(b.N[c][k]);
        }
      }
    }
  }
}

void DetailMapping::Map(
  const BSplineLattice& lattice, double scale, Points3& points, Points3* normals) const
{
  this->Map(lattice, scale, OutputOf(this->UV.size(), points, normals));
}

void DetailMapping::Map(
  const BSplineLattice& lattice, double scale, const MappingOutput& output) const
{
  if (!lattice.IsValid())
  {
    throw Error("the base surface lattice is invalid (empty domain or non-finite control points)");
  }
  ParallelFor(0, this->UV.size(), [&](std::size_t begin, std::size_t end) {
    this->MapPoints(lattice, nullptr, begin, end - begin, scale, output);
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
  if (points.size() != this->UV.size() || (normals && normals->size() != this->UV.size()))
  {
    throw Error("an incremental mapping needs the output of a previous full mapping");
  }
  return this->Update(
    previous, current, scale, OutputOf(this->UV.size(), points, normals), updatedPoints);
}

std::size_t DetailMapping::Update(const BSplineLattice& previous, const BSplineLattice& current,
  double scale, const MappingOutput& output, std::vector<Index>* updatedPoints)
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
  return this->UpdateControlPoints(current, changed, scale, output, updatedPoints);
}

std::size_t DetailMapping::UpdateControlPoints(const BSplineLattice& current,
  const std::vector<int>& changed, double scale, Points3& points, Points3* normals,
  std::vector<Index>* updatedPoints)
{
  if (points.size() != this->UV.size() || (normals && normals->size() != this->UV.size()))
  {
    throw Error("an incremental mapping needs the output of a previous full mapping");
  }
  return this->UpdateControlPoints(
    current, changed, scale, OutputOf(this->UV.size(), points, normals), updatedPoints);
}

std::size_t DetailMapping::UpdateControlPoints(const BSplineLattice& current,
  const std::vector<int>& changed, double scale, const MappingOutput& output,
  std::vector<Index>* updatedPoints)
{
  if (!current.IsValid())
  {
    throw Error("the base surface lattice is invalid (empty domain or non-finite control points)");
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
  if (updated == this->UV.size() && !updatedPoints)
  {
    // every point moves: in storage order, which reads the arrays straight through
    this->Map(current, scale, output);
    return updated;
  }
  ParallelFor(
    0, spans.size(),
    [&](std::size_t begin, std::size_t end) {
      for (std::size_t s = begin; s < end; ++s)
      {
        const Index k = spans[s];
        const Index e = this->BucketOffsets[k];
        this->MapPoints(current, this->BucketPoints.data() + e, 0,
          static_cast<std::size_t>(this->BucketOffsets[k + 1] - e), scale, output);
      }
    },
    4);
  return updated;
}

} // namespace pointdetail
