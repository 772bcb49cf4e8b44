#include "DirectFFD.h"

#include "Error.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <string>

namespace pointdetail
{

BSplineLattice ApplyDirectFFD(
  const BSplineLattice& lattice, const std::vector<SurfaceConstraint>& constraints)
{
  if (!lattice.IsValid())
  {
    throw Error("the base surface lattice is invalid (empty domain or non-finite control points)");
  }
  if (constraints.empty())
  {
    throw Error("direct FFD needs at least one constraint (a surface point and its target)");
  }
  const auto& b = lattice.Bounds();
  const Index k = static_cast<Index>(constraints.size());
  std::vector<std::array<int, 16>> indices(static_cast<std::size_t>(k));
  std::vector<std::array<double, 16>> weights(static_cast<std::size_t>(k));
  Eigen::MatrixX3d moves(k, 3);
  for (Index c = 0; c < k; ++c)
  {
    const SurfaceConstraint& constraint = constraints[c];
    if (!constraint.UV.allFinite() || !constraint.Target.allFinite())
    {
      throw Error("constraint " + std::to_string(c) + " has a NaN or infinite value");
    }
    const double u = constraint.UV.x();
    const double v = constraint.UV.y();
    if (u < b[0] || u > b[1] || v < b[2] || v > b[3])
    {
      throw Error("constraint " + std::to_string(c) + " at (" + std::to_string(u) + ", " +
        std::to_string(v) + ") is outside the parameter domain");
    }
    lattice.Weights(u, v, indices[c], weights[c]);
    moves.row(c) = (constraint.Target - lattice.Evaluate(u, v)).transpose();
  }
  // B B^T: two constraints interact only through the control points they share
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(k, k);
  for (Index a = 0; a < k; ++a)
  {
    for (Index c = a; c < k; ++c)
    {
      double sum = 0.0;
      for (int i = 0; i < 16; ++i)
      {
        for (int j = 0; j < 16; ++j)
        {
          if (indices[a][i] == indices[c][j])
          {
            sum += weights[a][i] * weights[c][j];
          }
        }
      }
      gram(a, c) = gram(c, a) = sum;
    }
  }
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(gram);
  const Eigen::MatrixX3d multipliers = decomposition.solve(moves);
  // dP = B^T lambda
  BSplineLattice result = lattice;
  auto& control = result.Points();
  for (Index c = 0; c < k; ++c)
  {
    for (int i = 0; i < 16; ++i)
    {
      control[indices[c][i]] += weights[c][i] * multipliers.row(c).transpose();
    }
  }
  // rank-deficient B B^T: consistent only when the least-squares change meets every target
  double scale = 0.0;
  for (const auto& p : lattice.Points())
  {
    scale = std::max(scale, p.cwiseAbs().maxCoeff());
  }
  scale = std::max(scale, moves.cwiseAbs().maxCoeff());
  for (Index c = 0; c < k; ++c)
  {
    const double miss =
      (result.Evaluate(constraints[c].UV.x(), constraints[c].UV.y()) - constraints[c].Target)
        .norm();
    if (!(miss <= 1e-9 * std::max(scale, 1e-300)))
    {
      throw Error("the constraints contradict each other (constraint " + std::to_string(c) +
        " is missed by " + std::to_string(miss) +
        "): the same surface point, or points too close " +
        "for the lattice to tell apart, sent to different places");
    }
  }
  return result;
}

} // namespace pointdetail
