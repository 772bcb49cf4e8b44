#include "ParameterWarp.h"

#include "Error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pointdetail
{

namespace
{
double Bubble(const Vector2& x, Vector2* gradient)
{
  const double u = x.x(), v = x.y();
  if (gradient)
  {
    *gradient =
      Vector2(16.0 * (1.0 - 2.0 * u) * v * (1.0 - v), 16.0 * u * (1.0 - u) * (1.0 - 2.0 * v));
  }
  return 16.0 * u * (1.0 - u) * v * (1.0 - v);
}

bool Inside(const Vector2& x)
{
  return x.allFinite() && x.x() > 0.0 && x.x() < 1.0 && x.y() > 0.0 && x.y() < 1.0;
}
} // namespace

ParameterWarp::ParameterWarp(const Points2& source, const Points2& target)
  : Centers(source)
{
  if (source.size() != target.size())
  {
    throw Error("the feature pairs do not match: " + std::to_string(source.size()) +
      " source features but " + std::to_string(target.size()) + " target features");
  }
  const std::size_t n = source.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!Inside(source[i]) || !Inside(target[i]))
    {
      throw Error("feature pair " + std::to_string(i) +
        " lies on or outside the border of the parameter domain (features must be inside the "
        "patch)");
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 1; j < n; ++j)
    {
      if ((source[i] - source[j]).norm() < 1e-12)
      {
        throw Error("source features " + std::to_string(i) + " and " + std::to_string(j) +
          " are at the same place of the patch");
      }
    }
  }
  // The Gaussians' width trades smoothness (wide) against conditioning and locality (narrow):
  // of a few widths, the warp that stays farthest from folding over is kept.
  double best = -std::numeric_limits<double>::infinity();
  std::vector<Vector2> bestWeights;
  double bestWidth = 0.0;
  for (const double width : { 0.5, 0.35, 0.25, 0.18, 0.12, 0.08 })
  {
    this->Width = width;
    if (!this->Solve(source, target))
    {
      continue;
    }
    const double smallest = this->SmallestOnGrid(source);
    if (smallest > best)
    {
      best = smallest;
      bestWeights = this->Weights;
      bestWidth = width;
    }
  }
  if (bestWeights.size() != n)
  {
    throw Error(
      "the feature pairs cannot be met by one smooth warp (the interpolation is singular)");
  }
  this->Weights = bestWeights;
  this->Width = bestWidth;
  this->Smallest = best;
  if (!(this->Smallest > 0.0))
  {
    throw Error("the feature pairs fold the parameter domain over (the warp's Jacobian falls to " +
      std::to_string(this->Smallest) +
      "): pairs that cross each other or move too far cannot be met "
      "one-to-one; drop or move some");
  }
}

bool ParameterWarp::Solve(const Points2& source, const Points2& target)
{
  // psi_i = (target_i - source_i) / b(source_i), interpolated by Gaussians alone: psi then
  // fades away from the features, so that near the border, where b is steep, b psi stays flat
  // (an affine part would not fade, and fold the domain there)
  const auto m = static_cast<Eigen::Index>(source.size());
  this->Weights.assign(source.size(), Vector2::Zero());
  if (m == 0)
  {
    return true;
  }
  Eigen::MatrixXd system(m, m);
  Eigen::MatrixXd right(m, 2);
  for (Eigen::Index i = 0; i < m; ++i)
  {
    const Vector2& x = source[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < m; ++j)
    {
      const double r = (x - source[static_cast<std::size_t>(j)]).norm() / this->Width;
      system(i, j) = std::exp(-r * r);
    }
    right.row(i) = (target[static_cast<std::size_t>(i)] - x).transpose() / Bubble(x, nullptr);
  }
  const Eigen::MatrixXd solution = system.ldlt().solve(right);
  for (Eigen::Index i = 0; i < m; ++i)
  {
    this->Weights[static_cast<std::size_t>(i)] = solution.row(i).transpose();
  }
  for (std::size_t i = 0; i < source.size(); ++i)
  {
    if (!(((*this)(source[i]) - target[i]).norm() <= 1e-9))
    {
      return false; // too ill-conditioned at this width to meet the pairs exactly
    }
  }
  return true;
}

double ParameterWarp::SmallestOnGrid(const Points2& source) const
{
  // one-to-one: the Jacobian must stay positive everywhere (a dense grid, and the features)
  constexpr int grid = 200;
  double smallest = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= grid; ++j)
  {
    for (int i = 0; i <= grid; ++i)
    {
      smallest = std::min(smallest, this->Jacobian(Vector2(double(i) / grid, double(j) / grid)));
    }
  }
  for (const auto& x : source)
  {
    smallest = std::min(smallest, this->Jacobian(x));
  }
  return smallest;
}

Vector2 ParameterWarp::Psi(const Vector2& uv, Eigen::Matrix2d* gradient) const
{
  Vector2 value = Vector2::Zero();
  if (gradient)
  {
    gradient->setZero();
  }
  for (std::size_t i = 0; i < this->Centers.size(); ++i)
  {
    const Vector2 d = uv - this->Centers[i];
    const double g = std::exp(-d.squaredNorm() / (this->Width * this->Width));
    value += g * this->Weights[i];
    if (gradient)
    {
      *gradient += this->Weights[i] * (-2.0 * g / (this->Width * this->Width) * d).transpose();
    }
  }
  return value;
}

Vector2 ParameterWarp::operator()(const Vector2& uv) const
{
  // outside the square (foot points may leave it by a little) the bubble changes sign: the
  // warp is the identity there, as on the border
  if (!(uv.x() > 0.0 && uv.x() < 1.0 && uv.y() > 0.0 && uv.y() < 1.0))
  {
    return uv;
  }
  return uv + Bubble(uv, nullptr) * this->Psi(uv, nullptr);
}

double ParameterWarp::Jacobian(const Vector2& uv) const
{
  Vector2 db;
  const double b = Bubble(uv, &db);
  Eigen::Matrix2d dpsi;
  const Vector2 psi = this->Psi(uv, &dpsi);
  // d/dx (b psi) = psi (grad b)^T + b grad psi
  const Eigen::Matrix2d jacobian = Eigen::Matrix2d::Identity() + psi * db.transpose() + b * dpsi;
  return jacobian.determinant();
}

} // namespace pointdetail
