#include "FaceParameterization.h"

#include "CoincidentPoints.h"
#include "PositionOrder.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

namespace pointdetail
{
namespace
{

// tan(angle / 2) at `at` in the triangle (at, b, c), stable for thin triangles
double HalfAngleTangent(const Vector3& at, const Vector3& b, const Vector3& c)
{
  const Vector3 e = b - at, f = c - at;
  const double denominator = e.norm() * f.norm() + e.dot(f);
  return denominator > 0.0 ? e.cross(f).norm() / denominator : 0.0;
}

// The boundary loops of the faces (edges of one face), each as its cycle of vertices, or an
// empty list with `why` set when a vertex has other than two boundary edges.
std::vector<IndexList> BoundaryLoops(
  const std::unordered_map<std::uint64_t, int>& uses, std::string& why)
{
  std::map<Index, std::vector<Index>> around; // (ordered: the loops come out alike every run)
  for (const auto& [key, count] : uses)
  {
    if (count == 1)
    {
      const Index a = static_cast<Index>(key >> 32), b = static_cast<Index>(key & 0xffffffffu);
      around[a].push_back(b);
      around[b].push_back(a);
    }
  }
  std::vector<IndexList> loops;
  std::map<Index, bool> visited;
  for (const auto& [start, next] : around)
  {
    if (next.size() != 2)
    {
      why = "a vertex where the faces' boundary touches itself";
      return {};
    }
    if (visited[start])
    {
      continue;
    }
    IndexList cycle;
    Index previous = -1, current = start;
    while (!visited[current])
    {
      visited[current] = true;
      cycle.push_back(current);
      const auto& n = around[current];
      const Index step = n[0] != previous ? n[0] : n[1];
      previous = current;
      current = step;
    }
    loops.push_back(std::move(cycle));
  }
  return loops;
}

// Splits every inner edge whose ends lie on one side of the rectangle (a "dividing edge",
// Floater 2003) at its midpoint, a vertex of the solve only: the faces between such an edge and
// the side have every corner on one line and flatten to nothing, while a map without dividing
// edges is one-to-one.
void SplitDividingEdges(const std::vector<char>& onLoop, const Points2& uv, Points3& where,
  std::vector<std::array<Index, 3>>& faces)
{
  const std::size_t real = onLoop.size();
  double lo[2] = { std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[2] = { -lo[0], -lo[1] };
  for (std::size_t v = 0; v < real; ++v)
  {
    if (onLoop[v])
    {
      for (int c = 0; c < 2; ++c)
      {
        lo[c] = std::min(lo[c], uv[v][c]);
        hi[c] = std::max(hi[c], uv[v][c]);
      }
    }
  }
  auto sameSide = [&](Index a, Index b) {
    if (a >= static_cast<Index>(real) || b >= static_cast<Index>(real) ||
      !onLoop[static_cast<std::size_t>(a)] || !onLoop[static_cast<std::size_t>(b)])
    {
      return false;
    }
    const Vector2& p = uv[static_cast<std::size_t>(a)];
    const Vector2& q = uv[static_cast<std::size_t>(b)];
    for (int c = 0; c < 2; ++c)
    {
      if (p[c] == q[c] && (p[c] == lo[c] || p[c] == hi[c]))
      {
        return true;
      }
    }
    return false;
  };
  std::unordered_map<std::uint64_t, int> uses;
  for (const auto& t : faces)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++uses[EdgeKey(t[c], t[(c + 1) % 3])];
    }
  }
  // split in the order of the edges' ends' positions: where two dividing edges share a face,
  // the order decides the faces, and it must not follow the points' numbers
  std::vector<std::pair<Index, Index>> dividing;
  for (const auto& [key, count] : uses)
  {
    Index a = static_cast<Index>(key >> 32), b = static_cast<Index>(key & 0xffffffffu);
    if (count == 2 && sameSide(a, b))
    {
      if (LowerByPosition(where, b, a))
      {
        std::swap(a, b);
      }
      dividing.emplace_back(a, b);
    }
  }
  std::sort(dividing.begin(), dividing.end(), [&](const auto& e, const auto& f) {
    return e.first != f.first ? LowerByPosition(where, e.first, f.first)
                              : LowerByPosition(where, e.second, f.second);
  });
  for (const auto& [a, b] : dividing)
  {
    const std::uint64_t key = EdgeKey(a, b);
    where.push_back(
      0.5 * (where[static_cast<std::size_t>(a)] + where[static_cast<std::size_t>(b)]));
    const Index middle = static_cast<Index>(where.size()) - 1;
    const std::size_t before = faces.size();
    for (std::size_t f = 0; f < before; ++f)
    {
      auto& t = faces[f];
      for (int c = 0; c < 3; ++c)
      {
        if (EdgeKey(t[c], t[(c + 1) % 3]) == key)
        {
          const std::array<Index, 3> whole = t;
          t = { whole[c], middle, whole[(c + 2) % 3] };
          faces.push_back({ middle, whole[(c + 1) % 3], whole[(c + 2) % 3] });
          break;
        }
      }
    }
  }
}

// Closes every boundary loop of the faces other than the outer one (`onLoop`'s) by a fan of
// triangles around a new vertex at its centroid, appended to `where`; returns their number.
Index CloseHoles(const std::vector<IndexList>& loops, const std::vector<char>& onLoop,
  Points3& where, std::vector<std::array<Index, 3>>& closed)
{
  Index holes = 0;
  for (const IndexList& cycle : loops)
  {
    if (onLoop[static_cast<std::size_t>(cycle.front())])
    {
      continue;
    }
    Vector3 center = Vector3::Zero();
    for (const Index v : cycle)
    {
      center += where[static_cast<std::size_t>(v)];
    }
    where.push_back(center / static_cast<double>(cycle.size()));
    const Index middle = static_cast<Index>(where.size()) - 1;
    for (std::size_t k = 0; k < cycle.size(); ++k)
    {
      closed.push_back({ cycle[k], cycle[(k + 1) % cycle.size()], middle });
    }
    ++holes;
  }
  return holes;
}

// A disk once its holes are closed: V - E + F = 1 (with every face joined to the loop).
bool IsDiskOnceClosed(const std::vector<std::array<Index, 3>>& closed, std::size_t vertexCount)
{
  std::unordered_map<std::uint64_t, int> edges;
  std::vector<char> used(vertexCount, 0);
  for (const auto& t : closed)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++edges[EdgeKey(t[c], t[(c + 1) % 3])];
      used[static_cast<std::size_t>(t[c])] = 1;
    }
  }
  const Index vertices = static_cast<Index>(std::count(used.begin(), used.end(), 1));
  return vertices - static_cast<Index>(edges.size()) + static_cast<Index>(closed.size()) == 1;
}

// The mean value system over the closed faces, solved: one row per `inner` vertex (its row
// `unknown[v]`), the loop's parameters `uv` on the right; false with `why` when it cannot be.
bool SolveMeanValueSystem(const Points3& where, const std::vector<std::array<Index, 3>>& closed,
  const std::vector<Index>& unknown, const IndexList& inner, const Points2& uv,
  const FaceParameterizationOptions& options, Eigen::MatrixX2d& solution, std::string& why)
{
  // mean value weights: w_ij = (tan(a/2) + tan(b/2)) / |p_i - p_j|, a and b the angles at i
  // of the two faces on the edge ij, each face giving its half
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(static_cast<Eigen::Index>(inner.size()), 2);
  std::vector<double> diagonal(inner.size(), 0.0);
  for (const auto& t : closed)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Index i = t[c];
      const Index row = unknown[static_cast<std::size_t>(i)];
      if (row < 0)
      {
        continue;
      }
      const Vector3& pi = where[static_cast<std::size_t>(i)];
      const double tangent = HalfAngleTangent(pi, where[static_cast<std::size_t>(t[(c + 1) % 3])],
        where[static_cast<std::size_t>(t[(c + 2) % 3])]);
      for (const Index j : { t[(c + 1) % 3], t[(c + 2) % 3] })
      {
        const double length = (where[static_cast<std::size_t>(j)] - pi).norm();
        const double w = length > 0.0 ? tangent / length : 0.0;
        diagonal[static_cast<std::size_t>(row)] += w;
        const Index column = unknown[static_cast<std::size_t>(j)];
        if (column >= 0)
        {
          entries.emplace_back(row, column, -w);
        }
        else
        {
          rhs.row(row) += w * uv[static_cast<std::size_t>(j)].transpose();
        }
      }
    }
  }
  for (std::size_t k = 0; k < inner.size(); ++k)
  {
    if (!(diagonal[k] > 0.0))
    {
      why = "a vertex whose faces have no area";
      return false;
    }
    entries.emplace_back(static_cast<Index>(k), static_cast<Index>(k), diagonal[k]);
  }
  Eigen::SparseMatrix<double> matrix(
    static_cast<Eigen::Index>(inner.size()), static_cast<Eigen::Index>(inner.size()));
  matrix.setFromTriplets(entries.begin(), entries.end());
  if (static_cast<Index>(inner.size()) <= options.DirectSolverLimit)
  {
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> solver;
    solver.compute(matrix);
    if (solver.info() != Eigen::Success)
    {
      why = "the system over the faces could not be factored (faces not joined to the loop)";
      return false;
    }
    solution = solver.solve(rhs);
  }
  else
  {
    Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::IncompleteLUT<double>> solver;
    solver.setTolerance(1e-12);
    solver.setMaxIterations(options.MaximumIterations);
    solver.compute(matrix);
    Eigen::MatrixX2d guess(matrix.rows(), 2);
    for (std::size_t k = 0; k < inner.size(); ++k)
    {
      const Index v = inner[k];
      guess.row(static_cast<Eigen::Index>(k)) = v < static_cast<Index>(uv.size())
        ? uv[static_cast<std::size_t>(v)].transpose()
        : Eigen::RowVector2d(0.5, 0.5);
    }
    solution = solver.solveWithGuess(rhs, guess);
  }
  if (!solution.allFinite())
  {
    why = "the system over the faces has no finite solution (faces not joined to the loop)";
    return false;
  }
  // (an iterative solver that stopped short, or a factorisation of a singular system)
  const double residual =
    (matrix * solution - rhs).norm() / std::max(rhs.norm(), std::numeric_limits<double>::min());
  if (!(residual <= 1e-6))
  {
    why = "the system over the faces was not solved (relative residual " +
      std::to_string(residual) + ")";
    return false;
  }
  return true;
}

} // namespace

FaceParameterizationReport ParameterizeOverFaces(const Points3& points,
  const std::vector<std::array<Index, 3>>& faces, const std::vector<char>& fixed, Points2& uv,
  const FaceParameterizationOptions& options)
{
  FaceParameterizationReport report;
  const std::vector<Index> first = FirstAtSamePosition(points);
  auto vertex = [&](Index i) { return first[static_cast<std::size_t>(i)]; };
  std::vector<std::array<Index, 3>> triangles;
  std::unordered_map<std::uint64_t, int> uses;
  for (const auto& f : faces)
  {
    const std::array<Index, 3> t{ vertex(f[0]), vertex(f[1]), vertex(f[2]) };
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
    {
      continue; // collapsed by merged points
    }
    triangles.push_back(t);
    for (int c = 0; c < 3; ++c)
    {
      if (++uses[EdgeKey(t[c], t[(c + 1) % 3])] > 2)
      {
        report.Why = "an edge of more than two faces";
        return report;
      }
    }
  }
  // the loop's points (merged into their first) must make one of the faces' boundary loops
  std::vector<char> onLoop(points.size(), 0);
  Index loopVertices = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (fixed[i])
    {
      const Index v = vertex(static_cast<Index>(i));
      uv[static_cast<std::size_t>(v)] = uv[i]; // (a copy may be the loop's)
      loopVertices += onLoop[static_cast<std::size_t>(v)] ? 0 : 1;
      onLoop[static_cast<std::size_t>(v)] = 1;
    }
  }
  std::vector<IndexList> loops = BoundaryLoops(uses, report.Why);
  if (!report.Why.empty())
  {
    return report;
  }
  bool outerFound = false;
  for (const IndexList& cycle : loops)
  {
    const auto along = std::count_if(cycle.begin(), cycle.end(),
      [&](Index v) { return onLoop[static_cast<std::size_t>(v)] != 0; });
    if (along == static_cast<std::ptrdiff_t>(cycle.size()) && along == loopVertices)
    {
      outerFound = true;
    }
    else if (along > 0)
    {
      report.Why = "the boundary loop leaves the faces' boundary";
      return report;
    }
  }
  if (!outerFound)
  {
    report.Why = "the boundary loop is not the faces' boundary";
    return report;
  }
  // holes: the other loops, closed by a fan around a vertex at their centroid
  Points3 where = points;
  std::vector<std::array<Index, 3>> closed = triangles;
  report.Holes = CloseHoles(loops, onLoop, where, closed);
  if (!IsDiskOnceClosed(closed, where.size()))
  {
    report.Why = "the faces are not a disk (a handle, or pieces apart from the loop's)";
    return report;
  }
  SplitDividingEdges(onLoop, uv, where, closed);
  // the unknowns: every vertex of the closed faces off the loop, numbered by position
  const Index real = static_cast<Index>(points.size());
  std::vector<Index> unknown(where.size(), -1);
  IndexList inner;
  for (const auto& t : closed)
  {
    for (const Index v : t)
    {
      if ((v >= real || !onLoop[static_cast<std::size_t>(v)]) &&
        unknown[static_cast<std::size_t>(v)] < 0)
      {
        unknown[static_cast<std::size_t>(v)] = 0;
        inner.push_back(v);
      }
    }
  }
  std::sort(
    inner.begin(), inner.end(), [&](Index a, Index b) { return LowerByPosition(where, a, b); });
  for (std::size_t k = 0; k < inner.size(); ++k)
  {
    unknown[static_cast<std::size_t>(inner[k])] = static_cast<Index>(k);
  }
  report.Unknowns = static_cast<Index>(inner.size());
  if (inner.empty())
  {
    report.Solved = true;
    return report;
  }
  Eigen::MatrixX2d solution;
  if (!SolveMeanValueSystem(where, closed, unknown, inner, uv, options, solution, report.Why))
  {
    return report;
  }
  for (std::size_t k = 0; k < inner.size(); ++k)
  {
    if (inner[k] < static_cast<Index>(points.size()))
    {
      uv[static_cast<std::size_t>(inner[k])] =
        solution.row(static_cast<Eigen::Index>(k)).transpose();
    }
  }
  // coincident points take their first's parameters
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    uv[i] = uv[static_cast<std::size_t>(first[i])];
  }
  report.Solved = true;
  return report;
}

} // namespace pointdetail
