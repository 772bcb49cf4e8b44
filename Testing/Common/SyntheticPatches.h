// PointDetail tests: synthetic patches with known geometry, shared by tests and benchmarks.
#pragma once

#include "BSplineLattice.h"
#include "Types.h"

#include <cmath>
#include <random>

namespace pointdetail::synthetic
{

/// A bump of height h and radius a at (cx, cy): h (1 - (r/a)^2)^3 inside, 0 outside (C2).
struct Bump
{
  double X;
  double Y;
  double Radius;
  double Height;

  double operator()(double x, double y) const
  {
    const double r2 = ((x - this->X) * (x - this->X) + (y - this->Y) * (y - this->Y)) /
      (this->Radius * this->Radius);
    return r2 < 1.0 ? this->Height * std::pow(1.0 - r2, 3) : 0.0;
  }
};

/// A lattice of spans x spans over [0,1]^2 whose control point over (x, y) is (x, y, z(x, y)):
/// the plane z = 0 by default, reproduced exactly (an affine map is).
template <typename Height>
BSplineLattice GraphLattice(int spans, Height z)
{
  BSplineLattice lattice(spans, spans, { 0.0, 1.0, 0.0, 1.0 });
  for (int j = 0; j < lattice.SizeV(); ++j)
  {
    for (int i = 0; i < lattice.SizeU(); ++i)
    {
      const double x = (i - 1.0) / spans, y = (j - 1.0) / spans;
      lattice(i, j) = Vector3(x, y, z(x, y));
    }
  }
  return lattice;
}

inline BSplineLattice PlaneLattice(int spans)
{
  return GraphLattice(spans, [](double, double) { return 0.0; });
}

/// A square grid of n x n points over [0,1]^2 in the z = 0 plane, jittered in x and y by up to
/// `jitter` of the spacing, with z = sum of bumps. The parameters are the exact (x, y).
struct GridPatch
{
  Points3 Points;
  Points2 UV;
  Points3 Normals;
};

inline GridPatch MakeBumpyGrid(
  int n, const std::vector<Bump>& bumps, double jitter = 0.3, unsigned seed = 7)
{
  GridPatch patch;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  const double h = 1.0 / (n - 1);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      double x = i * h;
      double y = j * h;
      if (i > 0 && i < n - 1)
      {
        x += offset(random) * h;
      }
      if (j > 0 && j < n - 1)
      {
        y += offset(random) * h;
      }
      double z = 0.0;
      double gx = 0.0;
      double gy = 0.0;
      const double e = 1e-6;
      for (const auto& b : bumps)
      {
        z += b(x, y);
        gx += (b(x + e, y) - b(x - e, y)) / (2 * e);
        gy += (b(x, y + e) - b(x, y - e)) / (2 * e);
      }
      patch.Points.emplace_back(x, y, z);
      patch.UV.emplace_back(x, y);
      patch.Normals.push_back(Vector3(-gx, -gy, 1.0).normalized());
    }
  }
  return patch;
}

} // namespace pointdetail::synthetic

namespace pointdetail::synthetic
{

/// Wraps the z = 0 plane around a cylinder of radius R whose axis is parallel to y through
/// (cx, *, -R); a point at height z over the plane lands at distance R + z from the axis, so
/// heights along the normal are exactly kept.
struct CylinderBend
{
  double Radius;
  double CenterX = 0.5;

  Vector3 operator()(const Vector3& p) const
  {
    const double angle = (p.x() - this->CenterX) / this->Radius;
    const double r = this->Radius + p.z();
    return Vector3(this->CenterX + r * std::sin(angle), p.y(), r * std::cos(angle) - this->Radius);
  }

  /// Height of a point over the cylinder (its distance from the axis minus the radius).
  double Height(const Vector3& q) const
  {
    const double dx = q.x() - this->CenterX;
    const double dz = q.z() + this->Radius;
    return std::sqrt(dx * dx + dz * dz) - this->Radius;
  }
};

} // namespace pointdetail::synthetic

namespace pointdetail::synthetic
{

/// A disk-like patch: points of a disk of radius 0.5 around (0.5, 0.5), jittered grid inside
/// and `boundaryCount` points evenly on the rim (the boundary loop, counter-clockwise seen from
/// +z, listed in Boundary), lifted onto a surface by `lift` (x, y) -> (point, normal).
struct DiskPatch
{
  Points3 Points;
  Points3 Normals;
  IndexList Boundary;
};

template <typename Lift>
DiskPatch MakeDisk(int n, int boundaryCount, Lift lift, double jitter = 0.3, unsigned seed = 3)
{
  DiskPatch patch;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  const double h = 1.0 / (n - 1);
  const double rim = 0.5;
  for (int k = 0; k < boundaryCount; ++k)
  {
    const double a = 2.0 * M_PI * k / boundaryCount;
    const auto [p, normal] = lift(0.5 + rim * std::cos(a), 0.5 + rim * std::sin(a));
    patch.Boundary.push_back(static_cast<Index>(patch.Points.size()));
    patch.Points.push_back(p);
    patch.Normals.push_back(normal);
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double x = i * h + offset(random) * h;
      const double y = j * h + offset(random) * h;
      const double r = std::hypot(x - 0.5, y - 0.5);
      if (r < rim - 0.5 * h)
      {
        const auto [p, normal] = lift(x, y);
        patch.Points.push_back(p);
        patch.Normals.push_back(normal);
      }
    }
  }
  return patch;
}

/// The plane z = sum of bumps.
inline auto BumpyPlane(std::vector<Bump> bumps)
{
  return [bumps](double x, double y) {
    double z = 0.0, gx = 0.0, gy = 0.0;
    const double e = 1e-6;
    for (const auto& b : bumps)
    {
      z += b(x, y);
      gx += (b(x + e, y) - b(x - e, y)) / (2 * e);
      gy += (b(x, y + e) - b(x, y - e)) / (2 * e);
    }
    return std::make_pair(Vector3(x, y, z), Vector3(-gx, -gy, 1.0).normalized());
  };
}

/// A cap of the sphere of radius R centred at (0.5, 0.5, -R'), the disk projected onto it.
inline auto SphereCap(double radius)
{
  return [radius](double x, double y) {
    const Vector3 d(x - 0.5, y - 0.5, 0.0);
    const double z = std::sqrt(std::max(0.0, radius * radius - d.squaredNorm()));
    const Vector3 p(x, y, z - radius);
    const Vector3 normal = Vector3(d.x(), d.y(), z).normalized();
    return std::make_pair(p, normal);
  };
}

/// A square piece of the unit sphere: a cube's face of half-width tan(angle) projected onto it,
/// n x n points evenly in its parameters (cell centres of the unit square).
struct SpherePiece
{
  Points2 UV;
  Points3 Points;
};

inline SpherePiece CubeFaceOnTheSphere(int n, double angle)
{
  SpherePiece piece;
  const double a = std::tan(angle);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double u = (i + 0.5) / n, v = (j + 0.5) / n;
      piece.UV.emplace_back(u, v);
      piece.Points.push_back(Vector3(a * (2 * u - 1), a * (2 * v - 1), 1.0).normalized());
    }
  }
  return piece;
}

} // namespace pointdetail::synthetic
