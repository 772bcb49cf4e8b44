#include "ParameterWarp.h"

#include "Error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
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
    *gradient = Vector2(16.0 * (1.0 - 2.0 * u) * v * (1.0 - v), 16.0 * u * (1.0 - u) * (1.0 - 2.0 * v));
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
    throw Error("the feature pairs do not match: " + std::to_string(source.size()) + " source features but " +
      std::to_string(target.size()) + " target features");
  }
  const std::size_t n = source.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!Inside(source[i]) || !Inside(target[i]))
    {
      throw Error("feature pair " + std::to_string(i) +
        " lies on or outside the border of the parameter domain (features must be inside the patch)");
    }
  }
  // Gaussians about as wide as the features are apart (a third of the domain at most)
  double nearest = 1.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 1; j < n; ++j)
    {
      const double d = (source[i] - source[j]).norm();
      if (d < 1e-12)
      {
        throw Error("source features " + std::to_string(i) + " and " + std::to_string(j) +
          " are at the same place of the patch");
      }
      nearest = std::min(nearest, d);
    }
  }
  this->Width = std::clamp(nearest, 0.05, 0.35);
  this->Weights.assign(n, Vector2::Zero());
  if (n > 0)
  {
    // psi_i = (target_i - source_i) / b(source_i); Gaussian kernel plus affine part
    const Eigen::Index m = static_cast<Eigen::Index>(n);
    Eigen::MatrixXd system = Eigen::MatrixXd::Zero(m + 3, m + 3);
    Eigen::MatrixXd right = Eigen::MatrixXd::Zero(m + 3, 2);
    for (Eigen::Index i = 0; i < m; ++i)
    {
      const Vector2& x = source[static_cast<std::size_t>(i)];
      for (Eigen::Index j = 0; j < m; ++j)
      {
        const double r = (x - source[static_cast<std::size_t>(j)]).norm() / this->Width;
        system(i, j) = std::exp(-r * r);
      }
      system(i, m) = system(m, i) = 1.0;
      system(i, m + 1) = system(m + 1, i) = x.x();
      system(i, m + 2) = system(m + 2, i) = x.y();
      right.row(i) = (target[static_cast<std::size_t>(i)] - x).transpose() / Bubble(x, nullptr);
    }
    // with fewer than three features the affine part is underdetermined: the smallest one
    const Eigen::MatrixXd solution = system.completeOrthogonalDecomposition().solve(right);
    for (Eigen::Index i = 0; i < m; ++i)
    {
      this->Weights[static_cast<std::size_t>(i)] = solution.row(i).transpose();
    }
    this->Affine = solution.bottomRows(3);
    for (std::size_t i = 0; i < n; ++i)
    {
      if (((*this)(source[i]) - target[i]).norm() > 1e-9)
      {
        throw Error("the feature pairs cannot be met by one smooth warp (pair " + std::to_string(i) +
          " is missed by " + std::to_string(((*this)(source[i]) - target[i]).norm()) + ")");
      }
    }
  }
  // one-to-one: the Jacobian must stay positive everywhere (a dense grid, and the features)
  constexpr int grid = 200;
  for (int j = 0; j <= grid; ++j)
  {
    for (int i = 0; i <= grid; ++i)
    {
      this->Smallest = std::min(this->Smallest, this->Jacobian(Vector2(double(i) / grid, double(j) / grid)));
    }
  }
  for (const auto& x : source)
  {
    this->Smallest = std::min(this->Smallest, this->Jacobian(x));
  }
  if (!(this->Smallest > 0.0))
  {
    throw Error("the feature pairs fold the parameter domain over (the warp's Jacobian falls to " +
      std::to_string(this->Smallest) + "): pairs that cross each other or move too far cannot be met "
      "one-to-one; drop or move some");
  }
}

Vector2 ParameterWarp::Psi(const Vector2& uv, Eigen::Matrix2d* gradient) const
{
  Vector2 value = this->Affine.row(0).transpose() + uv.x() * this->Affine.row(1).transpose() +
    uv.y() * this->Affine.row(2).transpose();
  if (gradient)
  {
    gradient->col(0) = this->Affine.row(1).transpose();
    gradient->col(1) = this->Affine.row(2).transpose();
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
