#include "DirectFFD.h"
#include "SyntheticPatches.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>

using namespace pointdetail;

namespace
{
BSplineLattice WavyLattice(int spans)
{
  return synthetic::GraphLattice(
    spans, [](double u, double v) { return 0.1 * std::sin(3 * u) * std::cos(2 * v); });
}
} // namespace

TEST(DirectFFD, MeetsEveryConstraintWithTheMinimumNormChange)
{
  const BSplineLattice lattice = WavyLattice(6);
  std::vector<SurfaceConstraint> constraints = {
    { Vector2(0.3, 0.4), Vector3(0.3, 0.4, 0.25) },
    { Vector2(0.32, 0.45), Vector3(0.35, 0.45, 0.2) },
    { Vector2(0.7, 0.7), Vector3(0.7, 0.6, -0.1) },
    { Vector2(0.9, 0.1), lattice.Evaluate(0.9, 0.1) }, // pinned
  };
  const BSplineLattice deformed = ApplyDirectFFD(lattice, constraints);
  for (const auto& c : constraints)
  {
    EXPECT_LT((deformed.Evaluate(c.UV.x(), c.UV.y()) - c.Target).norm(), 1e-9);
  }
  // the same problem as a dense least-squares solve: the minimum-norm dP of B dP = dQ
  const Index n = static_cast<Index>(lattice.Size());
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(static_cast<Index>(constraints.size()), n);
  Eigen::MatrixX3d moves(static_cast<Index>(constraints.size()), 3);
  for (std::size_t c = 0; c < constraints.size(); ++c)
  {
    std::array<int, 16> indices;
    std::array<double, 16> weights;
    lattice.Weights(constraints[c].UV.x(), constraints[c].UV.y(), indices, weights);
    for (int i = 0; i < 16; ++i)
    {
      basis(static_cast<Index>(c), indices[i]) += weights[i];
    }
    moves.row(static_cast<Index>(c)) =
      (constraints[c].Target - lattice.Evaluate(constraints[c].UV.x(), constraints[c].UV.y()))
        .transpose();
  }
  const Eigen::MatrixX3d expected = basis.completeOrthogonalDecomposition().solve(moves);
  for (Index p = 0; p < n; ++p)
  {
    const Vector3 change = deformed.Points()[p] - lattice.Points()[p];
    EXPECT_LT((change - expected.row(p).transpose()).norm(), 1e-12) << p;
  }
  // control points far from every constraint do not move
  EXPECT_EQ(deformed(0, lattice.SizeV() - 1), lattice(0, lattice.SizeV() - 1));
}

TEST(DirectFFD, RejectsBadConstraints)
{
  const BSplineLattice lattice = WavyLattice(4);
  EXPECT_THROW(ApplyDirectFFD(lattice, {}), std::exception);
  EXPECT_THROW(
    ApplyDirectFFD(lattice, { { Vector2(1.5, 0.5), Vector3(0, 0, 0) } }), std::exception);
  EXPECT_THROW(ApplyDirectFFD(lattice, { { Vector2(0.5, 0.5), Vector3(0, std::nan(""), 0) } }),
    std::exception);
  try
  {
    ApplyDirectFFD(lattice,
      { { Vector2(0.5, 0.5), Vector3(0, 0, 1) }, { Vector2(0.5, 0.5), Vector3(0, 0, 2) } });
    FAIL() << "one point sent to two places must be rejected";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find("contradict"), std::string::npos) << e.what();
  }
  // the same point twice with the same target is consistent
  const Vector3 target(0.5, 0.5, 0.3);
  const auto twice =
    ApplyDirectFFD(lattice, { { Vector2(0.5, 0.5), target }, { Vector2(0.5, 0.5), target } });
  EXPECT_LT((twice.Evaluate(0.5, 0.5) - target).norm(), 1e-9);
}
