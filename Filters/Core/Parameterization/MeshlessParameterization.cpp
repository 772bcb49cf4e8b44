#include "MeshlessParameterization.h"

#include "CoincidentPoints.h"
#include "ConvexEmbedding.h"
#include "DelaunayTriangulation2.h"
#include "Error.h"
#include "FaceParameterization.h"
#include "FoldOverCount.h"
#include "LocalDelaunayGraph.h"
#include "LocalRetriangulation.h"
#include "NeighborGraph.h"
#include "NormalEstimation.h"
#include "Parallel.h"
#include "PointSimplification.h"
#include "PositionOrder.h"
#include "RadixSort.h"
#include "RectangleBoundaryMap.h"
#include "SurfaceEdgeFlips.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <unordered_map>

namespace pointdetail
{

namespace
{

// The normals' mean direction (their sum), or the normal of the boundary loop's plane.
Vector3 PatchNormal(const Vector3& normalSum, const Points3& loop)
{
  if (normalSum.norm() > 0)
  {
    return normalSum.normalized();
  }
  // Newell's formula on the loop
  Vector3 area = Vector3::Zero();
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    area += loop[k].cross(loop[(k + 1) % loop.size()]);
  }
  return area.norm() > 0 ? Vector3(area.normalized()) : Vector3::UnitZ();
}

// Twice the signed area of the loop projected along `normal`.
double SignedArea(const Points3& loop, const Vector3& normal)
{
  Vector3 area = Vector3::Zero();
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    area += loop[k].cross(loop[(k + 1) % loop.size()]);
  }
  return area.dot(normal);
}

using SparseMatrix = Eigen::SparseMatrix<double>;

} // namespace

namespace
{

// Solves matrix x = rhs for the unknowns and stores them in `uv`: a direct factorisation up to
// DirectSolverLimit unknowns, beyond that (too much fill for little memory) a preconditioned
// iterative solver started at the centre of the rectangle. Throws when the result does not
// satisfy the system (an iterative solver that stopped short, a singular factorisation).
template <typename Direct, typename Iterative>
void SolveInto(const SparseMatrix& matrix, const Eigen::MatrixX2d& rhs, const IndexList& subset,
  const std::vector<Index>& unknown, const MeshlessParameterizationOptions& options, Points2& uv)
{
  Eigen::MatrixX2d solution;
  std::string how = "its factorisation";
  if (matrix.rows() <= options.DirectSolverLimit)
  {
    Direct solver;
    solver.compute(matrix);
    if (solver.info() != Eigen::Success)
    {
      throw Error("the parameterization system could not be factored");
    }
    solution = solver.solve(rhs);
  }
  else
  {
    Iterative solver;
    solver.setTolerance(1e-10);
    solver.setMaxIterations(options.MaximumIterations);
    solver.compute(matrix);
    const auto& b = options.Bounds;
    Eigen::MatrixX2d guess(matrix.rows(), 2);
    guess.col(0).setConstant(0.5 * (b[0] + b[1]));
    guess.col(1).setConstant(0.5 * (b[2] + b[3]));
    solution = solver.solveWithGuess(rhs, guess);
    how = "the iterative solver after " + std::to_string(solver.iterations()) + " of at most " +
      std::to_string(options.MaximumIterations) + " iterations";
  }
  if (!solution.allFinite())
  {
    throw Error("the parameterization system has no finite solution");
  }
  const double residual =
    (matrix * solution - rhs).norm() / std::max(rhs.norm(), std::numeric_limits<double>::min());
  if (!(residual <= 1e-6))
  {
    std::ostringstream message;
    message << "the parameterization system was not solved: " << how
            << " leaves a relative residual of " << residual << " (of " << matrix.rows()
            << " unknowns)";
    throw Error(message.str());
  }
  for (std::size_t k = 0; k < subset.size(); ++k)
  {
    if (unknown[k] >= 0)
    {
      uv[subset[k]] = solution.row(unknown[k]).transpose();
    }
  }
}

// Solves sum_j w_ij (u_i - u_j) = 0, w_ij = 1 / |p_i - p_j| over the graph's edges (symmetric),
// for the unknown points of the subset; the others (the boundary) are fixed in `uv`.
void SolveConvexCombinations(const NeighborGraph& graph, const IndexList& subset,
  const std::vector<Index>& unknown, Index unknowns, const MeshlessParameterizationOptions& options,
  Points2& uv)
{
  const Index m = static_cast<Index>(subset.size());
  const double longest =
    graph.Lengths.empty() ? 1.0 : *std::max_element(graph.Lengths.begin(), graph.Lengths.end());
  const double tiny = 1e-12 * std::max(longest, 1e-300);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(graph.NumberOfEdges() + unknowns));
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(unknowns, 2);
  for (Index k = 0; k < m; ++k)
  {
    const Index row = unknown[k];
    if (row < 0)
    {
      continue;
    }
    double diagonal = 0.0;
    for (Index e = graph.Offsets[k]; e < graph.Offsets[k + 1]; ++e)
    {
      const Index j = graph.Targets[e];
      const double w = 1.0 / std::max(graph.Lengths[e], tiny);
      diagonal += w;
      if (unknown[j] >= 0)
      {
        entries.emplace_back(row, unknown[j], -w);
      }
      else
      {
        rhs.row(row) += w * uv[subset[j]].transpose();
      }
    }
    entries.emplace_back(row, row, diagonal);
  }
  SparseMatrix matrix(unknowns, unknowns);
  matrix.setFromTriplets(entries.begin(), entries.end());
  entries.clear();
  entries.shrink_to_fit();

  SolveInto<Eigen::SimplicialLDLT<SparseMatrix>,
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
      Eigen::IncompleteCholesky<double>>>(matrix, rhs, subset, unknown, options, uv);
}

// Solves u_i = sum_j lambda_ij u_j (one row of convex weights per point, not symmetric) for the
// unknown points of the subset.
void SolveConvexWeights(const ConvexWeights& weights, const IndexList& subset,
  const std::vector<Index>& unknown, Index unknowns, const MeshlessParameterizationOptions& options,
  Points2& uv)
{
  const Index m = static_cast<Index>(subset.size());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(weights.Targets.size() + static_cast<std::size_t>(unknowns));
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(unknowns, 2);
  for (Index k = 0; k < m; ++k)
  {
    const Index row = unknown[k];
    if (row < 0)
    {
      continue;
    }
    entries.emplace_back(row, row, 1.0);
    for (Index e = weights.Offsets[k]; e < weights.Offsets[k + 1]; ++e)
    {
      const Index j = weights.Targets[e];
      if (unknown[j] >= 0)
      {
        entries.emplace_back(row, unknown[j], -weights.Weights[e]);
      }
      else
      {
        rhs.row(row) += weights.Weights[e] * uv[subset[j]].transpose();
      }
    }
  }
  SparseMatrix matrix(unknowns, unknowns);
  matrix.setFromTriplets(entries.begin(), entries.end());
  matrix.makeCompressed();
  SolveInto<Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>>,
    Eigen::BiCGSTAB<SparseMatrix, Eigen::IncompleteLUT<double>>>(
    matrix, rhs, subset, unknown, options, uv);
}

// One boundary point: its index here and its position in the loop.
struct LoopEntry
{
  Index Point;
  Index Position;
};

// SolveOverTriangulation: the subset's triangles from its first parameters, flipped to follow
// the surface, and the mean value solve over them, into `uv`; none (and `uv` as it was) when
// they are no disk bounded by the loop. Without given normals, the flips go by the triangles'
// own: each point's is the sum of its triangles' normals, wound as in UV.
std::vector<std::array<Index, 3>> SolveOverTriangulation(const Points3& points,
  const Points3& normals, bool normalsGiven, const std::vector<Index>& unknown,
  const std::array<double, 4>& bounds, Points2& uv, MeshlessParameterizationResult& result)
{
  // The loop's points make the triangulation's hull only when no inner point lies on a side.
  // An inner point whose ring is all loop points has its parameter on a side (up to rounding,
  // either way), where the triangulation would depend on that rounding: such points are left
  // out, and embedded into the triangles afterwards like the points not solved.
  const double inset = 1e-9 * std::max(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  std::vector<char> fixed(points.size(), 0);
  IndexList sites;
  IndexList onSide;
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    fixed[k] = unknown[k] < 0;
    const Vector2& p = uv[k];
    const bool inside = p.x() > bounds[0] + inset && p.x() < bounds[1] - inset &&
      p.y() > bounds[2] + inset && p.y() < bounds[3] - inset;
    (fixed[k] || inside ? sites : onSide).push_back(static_cast<Index>(k));
  }
  std::vector<std::array<Index, 3>> triangles = TriangulatedParameters(uv, &sites);
  Points3 up = normals;
  if (!normalsGiven)
  {
    up.assign(points.size(), Vector3::Zero());
    for (const auto& t : triangles)
    {
      const Vector3 n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
      for (const Index v : t)
      {
        up[static_cast<std::size_t>(v)] += n;
      }
    }
  }
  const SurfaceEdgeFlipReport flips = FlipTowardSurface(points, up, triangles, fixed);
  Index inverted = flips.InvertedAfter;
  if (inverted > 0)
  {
    RetriangulateInvertedRegions(points, up, triangles, fixed);
    inverted = FlipTowardSurface(points, up, triangles, fixed).InvertedAfter;
  }
  result.TriangulationFlips = flips.Flips;
  result.InvertedBeforeFlips = flips.InvertedBefore;
  Points2 solved = uv;
  const FaceParameterizationReport overFaces =
    ParameterizeOverFaces(points, triangles, fixed, solved);
  if (!overFaces.Solved)
  {
    result.TriangulationReport = overFaces.Why;
    return {};
  }
  if (!onSide.empty())
  {
    const ConvexEmbedding embedding(points, solved, triangles);
    for (const Index k : onSide)
    {
      solved[static_cast<std::size_t>(k)] = embedding.Embed(points[static_cast<std::size_t>(k)]);
    }
  }
  uv = std::move(solved);
  result.SolvedOverTriangulation = true;
  result.TriangleCount = static_cast<Index>(triangles.size());
  // the folds to report: triangles that face away from the normals, as the check of a mesh's
  // faces counts them (not those all on the loop, nor those too thin to have a side)
  std::vector<std::array<Index, 3>> judged;
  for (const auto& t : triangles)
  {
    if (!(fixed[static_cast<std::size_t>(t[0])] && fixed[static_cast<std::size_t>(t[1])] &&
          fixed[static_cast<std::size_t>(t[2])]))
    {
      judged.push_back(t);
    }
  }
  result.InvertedAfterFlips = inverted > 0 ? CountFoldOvers(points, up, uv, judged).Flipped : 0;
  result.InvertedOrThin = inverted;
  return triangles;
}

// The input checks of the meshless solve, alike on every process of `group`; throws Error.
void CheckMeshlessInput(const Points3& points, const Points3& normals,
  const std::vector<LoopEntry>& loopHere, Index loopLength, Index n,
  const MeshlessParameterizationOptions& options)
{
  const Index local = static_cast<Index>(points.size());
  if (n < 4)
  {
    throw Error("a patch needs at least 4 points to be parameterized");
  }
  if (!normals.empty() && static_cast<Index>(normals.size()) != local)
  {
    throw Error("the numbers of normals and points differ");
  }
  if (options.NumberOfNeighbors < 3)
  {
    throw Error("the number of neighbours must be at least 3");
  }
  if (loopLength < 4)
  {
    throw Error("the boundary loop needs at least 4 points; is the patch disk-like?");
  }
  const auto& b = options.Bounds;
  if (!(b[1] > b[0]) || !(b[3] > b[2]))
  {
    throw Error("the parameter rectangle is empty");
  }
  std::vector<char> onLoop(static_cast<std::size_t>(local), 0);
  for (const LoopEntry& e : loopHere)
  {
    if (e.Point < 0 || e.Point >= local)
    {
      throw Error("a boundary index is out of range");
    }
    if (onLoop[static_cast<std::size_t>(e.Point)])
    {
      throw Error("the boundary loop visits a point twice: it is not a simple closed loop");
    }
    onLoop[static_cast<std::size_t>(e.Point)] = 1;
  }
  if (loopLength == n)
  {
    throw Error("every point is on the boundary: there is no interior to parameterize");
  }
}

// The boundary loop whole on every process, counter-clockwise seen from the normals (so that
// the UV orientation matches them), placed on the rectangle's sides.
struct PlacedLoop
{
  std::vector<std::int64_t> Keys; // in loop order
  Points3 Points;
  std::unordered_map<std::int64_t, Index> Place; // key -> position in the (oriented) loop
  std::array<Index, 4> Corners;                  // positions in the oriented loop
  RectangleBoundary Rectangle;
};

PlacedLoop PlaceLoop(const Points3& points, const Points3& normals,
  const std::vector<std::int64_t>& keys, const std::vector<LoopEntry>& loopHere, Index loopLength,
  const MeshlessParameterizationOptions& options, const ProcessGroup& group, bool anyNormals,
  MeshlessParameterizationResult& result)
{
  PlacedLoop loop;
  loop.Keys.assign(static_cast<std::size_t>(loopLength), -1);
  loop.Points.resize(static_cast<std::size_t>(loopLength));
  std::vector<std::int64_t> entry;
  std::vector<double> where;
  for (const LoopEntry& e : loopHere)
  {
    entry.insert(entry.end(), { e.Position, keys[e.Point] });
    where.insert(where.end(), { points[e.Point].x(), points[e.Point].y(), points[e.Point].z() });
  }
  const std::vector<std::int64_t> entries = group.Gather(entry);
  const std::vector<double> positions = group.Gather(where);
  for (std::size_t k = 0; 2 * k < entries.size(); ++k)
  {
    const Index at = entries[2 * k];
    if (at < 0 || at >= loopLength || loop.Keys[at] >= 0)
    {
      throw Error("the boundary loop's positions are not 0 to " + std::to_string(loopLength - 1) +
        ", each once");
    }
    loop.Keys[at] = entries[2 * k + 1];
    loop.Points[at] = Vector3(positions[3 * k], positions[3 * k + 1], positions[3 * k + 2]);
  }
  std::vector<double> sum(3, 0.0);
  for (const auto& m : normals)
  {
    for (int c = 0; c < 3; ++c)
    {
      sum[static_cast<std::size_t>(c)] += m[c];
    }
  }
  group.Sum(sum);
  const Vector3 normal = PatchNormal(Vector3(sum[0], sum[1], sum[2]), loop.Points);
  std::array<Index, 4> corners = options.Corners;
  if (anyNormals && SignedArea(loop.Points, normal) < 0)
  {
    std::reverse(loop.Points.begin(), loop.Points.end());
    std::reverse(loop.Keys.begin(), loop.Keys.end());
    result.LoopReversed = true;
    for (auto& c : corners)
    {
      c = c >= 0 ? loopLength - 1 - c : c;
    }
    std::sort(corners.begin(), corners.end());
  }
  if (std::all_of(corners.begin(), corners.end(), [](Index c) { return c < 0; }))
  {
    corners = ChooseCorners(loop.Points, normal);
  }
  else if (std::any_of(corners.begin(), corners.end(), [](Index c) { return c < 0; }))
  {
    throw Error("give all four corners, or none");
  }
  loop.Corners = corners;
  loop.Rectangle = MapBoundaryToRectangle(loop.Points, corners, options.Bounds);
  result.Corners = corners;
  if (result.LoopReversed)
  {
    // report corners as positions in the caller's loop
    for (auto& c : result.Corners)
    {
      c = loopLength - 1 - c;
    }
  }
  for (Index k = 0; k < loopLength; ++k)
  {
    loop.Place[loop.Keys[static_cast<std::size_t>(k)]] = k;
  }
  return loop;
}

// The solved subset, gathered in key order on every process: simplified points plus their
// share of the loop, as many loop points as the subset's own spacing puts round it (about four
// times the square root of its size), the corners always: a loop far denser than the subset
// inside it skews the convex combinations of the subset's points next to it and folds the
// rim (a disk of 1M points, 10,000 in the subset, had 13,401 folded triangles there). The
// loop's other points keep their places on the rectangle, known without solving.
struct SolvedSubset
{
  IndexList Chosen;             // this process's points in it
  std::vector<char> LoopSolved; // per loop position
  KeyedRecords Records;         // x y z nx ny nz, by key
  Points3 Points;
  Points3 Normals;
  std::unordered_map<std::int64_t, Index> Of; // key -> subset index
};

} // namespace

Index AutomaticSimplifiedPointCount(Index n)
{
  return n >= 5000 ? std::min<Index>(10000, n / 5) : 0;
}

namespace
{

SolvedSubset ChooseSolvedSubset(const Points3& points, const Points3& normals,
  const std::vector<std::int64_t>& keys, const std::vector<LoopEntry>& loopHere,
  const PlacedLoop& loop, Index n, const MeshlessParameterizationOptions& options,
  const ProcessGroup& group)
{
  const Index local = static_cast<Index>(points.size());
  const Index loopLength = static_cast<Index>(loop.Keys.size());
  SolvedSubset subset;
  const Index asked = options.SimplifiedPointCount < 0 ? AutomaticSimplifiedPointCount(n)
                                                       : options.SimplifiedPointCount;
  const bool simplified = asked > 0 && asked < n;
  subset.LoopSolved.assign(static_cast<std::size_t>(loopLength), 1);
  if (simplified)
  {
    const Index stride = std::max<Index>(1,
      static_cast<Index>(
        static_cast<double>(loopLength) / (4.0 * std::sqrt(static_cast<double>(asked)))));
    for (Index k = 0; k < loopLength; ++k)
    {
      subset.LoopSolved[static_cast<std::size_t>(k)] = k % stride == 0 ||
        std::find(loop.Corners.begin(), loop.Corners.end(), k) != loop.Corners.end();
    }
  }
  IndexList boundaryHere;
  for (const LoopEntry& e : loopHere)
  {
    if (subset.LoopSolved[static_cast<std::size_t>(loop.Place.at(keys[e.Point]))])
    {
      boundaryHere.push_back(e.Point);
    }
  }
  if (simplified)
  {
    subset.Chosen = SimplifyPoints(points, keys, asked, boundaryHere, group);
  }
  else
  {
    subset.Chosen.resize(static_cast<std::size_t>(local));
    std::iota(subset.Chosen.begin(), subset.Chosen.end(), 0);
  }
  std::vector<std::int64_t> subsetKeys;
  std::vector<double> subsetData; // x, y, z, nx, ny, nz
  for (Index i : subset.Chosen)
  {
    subsetKeys.push_back(keys[i]);
    const Vector3 m = normals.empty() ? Vector3::Zero() : normals[i];
    subsetData.insert(
      subsetData.end(), { points[i].x(), points[i].y(), points[i].z(), m.x(), m.y(), m.z() });
  }
  subset.Records = GatherByKey(group, subsetKeys, subsetData, 6);
  const Index m = static_cast<Index>(subset.Records.Size());
  for (Index k = 1; k < m; ++k)
  {
    if (subset.Records.Keys[k] == subset.Records.Keys[k - 1])
    {
      throw Error("two points have the same number (key " + std::to_string(subset.Records.Keys[k]) +
        "): the points' numbering must be distinct");
    }
  }
  subset.Points.resize(static_cast<std::size_t>(m));
  subset.Normals.resize(static_cast<std::size_t>(m));
  for (Index k = 0; k < m; ++k)
  {
    const double* d = subset.Records.Row(static_cast<std::size_t>(k));
    subset.Points[k] = Vector3(d[0], d[1], d[2]);
    subset.Normals[k] = Vector3(d[3], d[4], d[5]);
    subset.Of[subset.Records.Keys[k]] = k;
  }
  return subset;
}

// Throws when a solved point cannot reach the boundary through the neighbour graph (the system
// would be singular). `unknown`: -1 for the boundary's points.
void CheckAnchored(const NeighborGraph& graph, const std::vector<Index>& unknown)
{
  std::vector<Index> labels;
  const Index components = graph.ConnectedComponents(labels);
  std::vector<char> anchored(static_cast<std::size_t>(components), 0);
  for (std::size_t k = 0; k < unknown.size(); ++k)
  {
    if (unknown[k] < 0)
    {
      anchored[static_cast<std::size_t>(labels[k])] = 1;
    }
  }
  Index floating = 0;
  for (std::size_t k = 0; k < unknown.size(); ++k)
  {
    floating += !anchored[static_cast<std::size_t>(labels[k])];
  }
  if (floating > 0)
  {
    throw Error(std::to_string(floating) + " points are not connected to the boundary through " +
      "their neighbourhoods (the patch falls apart): increase NumberOfNeighbors or check " +
      "that the patch is one piece");
  }
}

// The points not `placed`, in Morton's order of the cells of a 1024^3 grid over their box.
IndexList GridOrder(const Points3& points, const std::vector<char>& placed)
{
  Vector3 lo = Vector3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const Vector3& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  const double perCell = extent > 0.0 ? 1024.0 / extent : 0.0;
  std::vector<std::uint64_t> keys;
  IndexList order;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (!placed[i])
    {
      const Vector3 c = (points[i] - lo) * perCell;
      auto cell = [&](int axis) {
        return static_cast<std::uint64_t>(std::clamp(c[axis], 0.0, 1023.0));
      };
      keys.push_back(MortonKey(cell(0), cell(1), cell(2)));
      order.push_back(static_cast<Index>(i));
    }
  }
  RadixSortByKey(keys, order);
  return order;
}

// This process's points: the solved ones take their parameter, the loop's their place on the
// rectangle, the rest are embedded by barycentric coordinates in the nearest triangle of the
// subset's mesh; the subset's triangles among this process's points go to result.Triangles.
Points2 EmbedHere(const Points3& points, const std::vector<std::int64_t>& keys,
  const std::vector<LoopEntry>& loopHere, const PlacedLoop& loop, const SolvedSubset& subset,
  const Points2& subsetUV, const std::vector<std::array<Index, 3>>& subsetTriangles, Index n,
  MeshlessParameterizationResult& result)
{
  const std::size_t local = points.size();
  Points2 uv(local, Vector2::Zero());
  std::vector<char> placed(local, 0);
  for (Index i : subset.Chosen)
  {
    uv[i] = subsetUV[subset.Of.at(keys[i])];
    placed[static_cast<std::size_t>(i)] = 1;
  }
  for (const LoopEntry& e : loopHere)
  {
    uv[e.Point] = loop.Rectangle.UV[static_cast<std::size_t>(loop.Place.at(keys[e.Point]))];
    placed[static_cast<std::size_t>(e.Point)] = 1;
  }
  if (!subsetTriangles.empty())
  {
    std::unordered_map<std::int64_t, Index> here; // key -> this process's point
    for (Index i : subset.Chosen)
    {
      here[keys[i]] = i;
    }
    for (const auto& t : subsetTriangles)
    {
      std::array<Index, 3> mine{ -1, -1, -1 };
      for (int c = 0; c < 3; ++c)
      {
        const auto at = here.find(subset.Records.Keys[t[static_cast<std::size_t>(c)]]);
        mine[static_cast<std::size_t>(c)] = at == here.end() ? -1 : at->second;
      }
      if (mine[0] >= 0 && mine[1] >= 0 && mine[2] >= 0)
      {
        result.Triangles.push_back(mine);
      }
    }
  }
  if (static_cast<Index>(subset.Points.size()) < n)
  {
    const ConvexEmbedding embedding = subsetTriangles.empty()
      ? ConvexEmbedding(subset.Points, subsetUV)
      : ConvexEmbedding(subset.Points, subsetUV, subsetTriangles);
    // in the order of a grid over the points (the subset's parts each point reads stay in the
    // cache for the next ones, which lie near it: twice as fast as the points' own order)
    const IndexList order = GridOrder(points, placed);
    ParallelFor(0, order.size(), [&](std::size_t begin, std::size_t end) {
      std::vector<KdTree3::Neighbor> nearest;
      for (std::size_t k = begin; k < end; ++k)
      {
        const Index i = order[k];
        uv[i] = embedding.Embed(points[i], nearest);
      }
    });
  }
  return uv;
}

// The serial scheme over points split across `group` (one process: all of them). The small
// parts are gathered, so every process does the same with them: the boundary loop, the solved
// subset (its choice is distributed too); only the embedding of the other points is local.
MeshlessParameterizationResult ParameterizeDistinct(const Points3& points, const Points3& normals,
  const std::vector<std::int64_t>& keys, const std::vector<LoopEntry>& loopHere, Index loopLength,
  const MeshlessParameterizationOptions& options, const ProcessGroup& group,
  const ProgressFunction& progress)
{
  const Index local = static_cast<Index>(points.size());
  const Index n = static_cast<Index>(group.Sum(static_cast<double>(local)));
  ProgressRange report(progress, 0.0, 1.0);
  CheckMeshlessInput(points, normals, loopHere, loopLength, n, options);
  MeshlessParameterizationResult result;
  const bool anyNormals = group.Sum(normals.empty() ? 0.0 : 1.0) > 0.0;
  const PlacedLoop loop =
    PlaceLoop(points, normals, keys, loopHere, loopLength, options, group, anyNormals, result);
  report(0.05);
  result.Simplified.assign(static_cast<std::size_t>(local), 0);
  if (options.BoundaryOnly)
  {
    const auto& b = options.Bounds;
    result.UV.assign(
      static_cast<std::size_t>(local), Vector2(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3])));
    for (const LoopEntry& e : loopHere)
    {
      result.UV[static_cast<std::size_t>(e.Point)] =
        loop.Rectangle.UV[static_cast<std::size_t>(loop.Place.at(keys[e.Point]))];
    }
    report(1.0);
    return result;
  }

  SolvedSubset subset =
    ChooseSolvedSubset(points, normals, keys, loopHere, loop, n, options, group);
  for (Index i : subset.Chosen)
  {
    result.Simplified[i] = 1;
  }
  const Index m = static_cast<Index>(subset.Points.size());
  result.SolvedPointCount = m;
  report(0.15);

  // unknowns: the interior points of the subset; the boundary's parameters are fixed
  Points2 subsetUV(static_cast<std::size_t>(m), Vector2::Zero());
  std::vector<Index> unknown(static_cast<std::size_t>(m), 0);
  for (Index k = 0; k < loopLength; ++k)
  {
    const auto at = subset.Of.find(loop.Keys[k]);
    if (at == subset.Of.end())
    {
      if (subset.LoopSolved[static_cast<std::size_t>(k)])
      {
        throw Error("a boundary point is missing from the solved subset");
      }
      continue;
    }
    subsetUV[at->second] = loop.Rectangle.UV[k];
    unknown[at->second] = -1;
  }
  Index unknowns = 0;
  for (Index k = 0; k < m; ++k)
  {
    if (unknown[k] == 0)
    {
      unknown[k] = unknowns++;
    }
  }

  // tangent planes for the local Delaunay rings: the given normals, else estimated
  if (!anyNormals)
  {
    subset.Normals = EstimateNormals(subset.Points, options.NumberOfNeighbors,
      NeighborGraph::KNearest(subset.Points, options.NumberOfNeighbors));
  }
  const NeighborGraph graph =
    LocalDelaunayGraph(subset.Points, subset.Normals, options.NumberOfNeighbors);
  CheckAnchored(graph, unknown);
  report(0.3);

  IndexList identity(static_cast<std::size_t>(m));
  std::iota(identity.begin(), identity.end(), 0);
  if (options.Weights == MeshlessWeights::MeanValue)
  {
    SolveConvexWeights(
      MeanValueRingWeights(subset.Points, subset.Normals, options.NumberOfNeighbors), identity,
      unknown, unknowns, options, subsetUV);
  }
  else
  {
    SolveConvexCombinations(graph, identity, unknown, unknowns, options, subsetUV);
  }
  std::vector<std::array<Index, 3>> subsetTriangles;
  if (options.SolveOverTriangulation)
  {
    subsetTriangles = SolveOverTriangulation(
      subset.Points, subset.Normals, anyNormals, unknown, options.Bounds, subsetUV, result);
  }
  report(0.7);
  result.UV = EmbedHere(points, keys, loopHere, loop, subset, subsetUV, subsetTriangles, n, result);
  report(1.0);
  return result;
}

MeshlessParameterizationResult ParameterizeSerial(const Points3& points, const Points3& normals,
  const IndexList& boundary, const MeshlessParameterizationOptions& options,
  const ProgressFunction& progress)
{
  std::vector<std::int64_t> keys = options.PointKeys;
  if (keys.empty())
  {
    keys.resize(points.size());
    std::iota(keys.begin(), keys.end(), 0);
  }
  if (keys.size() != points.size())
  {
    throw Error("the numbers of point keys and points differ");
  }
  std::vector<LoopEntry> loop;
  for (std::size_t k = 0; k < boundary.size(); ++k)
  {
    loop.push_back({ boundary[k], static_cast<Index>(k) });
  }
  return ParameterizeDistinct(points, normals, keys, loop, static_cast<Index>(boundary.size()),
    options, ProcessGroup::Single(), progress);
}

// The result of the distinct positions given to every point: each copy takes its first's
// parameters, triangles and corners refer to the first points. `first`: the first point at each
// point's position; `compact`: a first point's index among the distinct ones.
MeshlessParameterizationResult ToEveryCopy(const MeshlessParameterizationResult& merged,
  const std::vector<Index>& first, const std::vector<Index>& compact, const IndexList& boundary,
  const IndexList& distinctBoundary)
{
  const std::size_t n = first.size();
  MeshlessParameterizationResult result = merged; // (the counts and reports as they are)
  result.UV.resize(n);
  result.Simplified.resize(n);
  std::vector<Index> firstOf(merged.UV.size(), -1); // distinct point -> the first point there
  for (std::size_t i = 0; i < n; ++i)
  {
    const Index c = compact[first[i]];
    result.UV[i] = merged.UV[c];
    result.Simplified[i] = first[i] == static_cast<Index>(i) ? merged.Simplified[c] : 0;
    firstOf[static_cast<std::size_t>(c)] =
      firstOf[static_cast<std::size_t>(c)] < 0 ? first[i] : firstOf[static_cast<std::size_t>(c)];
  }
  for (auto& t : result.Triangles)
  {
    t = { firstOf[static_cast<std::size_t>(t[0])], firstOf[static_cast<std::size_t>(t[1])],
      firstOf[static_cast<std::size_t>(t[2])] };
  }
  for (int k = 0; k < 4; ++k)
  {
    const Index b = distinctBoundary[merged.Corners[k]];
    const auto at = std::find_if(
      boundary.begin(), boundary.end(), [&](Index i) { return compact[first[i]] == b; });
    result.Corners[k] = at - boundary.begin();
  }
  return result;
}

} // namespace

MeshlessParameterizationResult ParameterizeMeshless(const Points3& points, const Points3& normals,
  const IndexList& boundary, const MeshlessParameterizationOptions& options,
  const ProgressFunction& progress)
{
  // Coincident samples (a mesh read with a vertex per face corner, merged scans) would be
  // neighbours at distance zero with no direction between them: parameterize the distinct
  // positions and give every copy its original's parameter.
  const std::vector<Index> first = FirstAtSamePosition(points);
  std::size_t copies = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    copies += first[i] != static_cast<Index>(i);
  }
  if (copies == 0)
  {
    return ParameterizeSerial(points, normals, boundary, options, progress);
  }
  std::vector<Index> compact(points.size(), -1);
  Points3 distinct, distinctNormals;
  distinct.reserve(points.size() - copies);
  distinctNormals.reserve(normals.empty() ? 0 : points.size() - copies);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (first[i] == static_cast<Index>(i))
    {
      compact[i] = static_cast<Index>(distinct.size());
      distinct.push_back(points[i]);
      if (!normals.empty())
      {
        distinctNormals.push_back(normals[i]);
      }
    }
  }
  if (!normals.empty() && normals.size() != points.size())
  {
    throw Error("the numbers of normals and points differ");
  }
  IndexList distinctBoundary;
  for (Index b : boundary)
  {
    if (b < 0 || b >= static_cast<Index>(points.size()))
    {
      throw Error("a boundary index is out of range");
    }
    const Index c = compact[first[b]];
    // copies next to each other on the loop are one boundary point
    if (distinctBoundary.empty() || distinctBoundary.back() != c)
    {
      distinctBoundary.push_back(c);
    }
  }
  if (distinctBoundary.size() > 1 && distinctBoundary.front() == distinctBoundary.back())
  {
    distinctBoundary.pop_back();
  }
  MeshlessParameterizationOptions distinctOptions = options;
  if (!options.PointKeys.empty())
  {
    if (options.PointKeys.size() != points.size())
    {
      throw Error("the numbers of point keys and points differ");
    }
    distinctOptions.PointKeys.clear();
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      if (first[i] == static_cast<Index>(i))
      {
        distinctOptions.PointKeys.push_back(options.PointKeys[i]);
      }
    }
  }
  if (std::any_of(options.Corners.begin(), options.Corners.end(), [](Index c) { return c >= 0; }))
  {
    // corners are loop positions: map them through the merge
    for (auto& corner : distinctOptions.Corners)
    {
      if (corner < 0 || corner >= static_cast<Index>(boundary.size()))
      {
        throw Error("a corner is not a position in the boundary loop");
      }
      const Index c = compact[first[boundary[corner]]];
      corner =
        std::find(distinctBoundary.begin(), distinctBoundary.end(), c) - distinctBoundary.begin();
    }
  }
  return ToEveryCopy(
    ParameterizeSerial(distinct, distinctNormals, distinctBoundary, distinctOptions, progress),
    first, compact, boundary, distinctBoundary);
}

} // namespace pointdetail

namespace pointdetail
{

namespace
{
// Of the points at one position, every one but the first in the order of the keys, with the
// key of that first (its stand-in): the positions gathered over `group`.
std::unordered_map<std::int64_t, std::int64_t> StandIns(
  const Points3& points, const std::vector<std::int64_t>& keys, const ProcessGroup& group)
{
  std::unordered_map<std::int64_t, std::int64_t> standIn;
  std::vector<double> positions;
  for (const Vector3& p : points)
  {
    positions.insert(positions.end(), { p.x(), p.y(), p.z() });
  }
  const KeyedRecords where = GatherByKey(group, keys, positions, 3);
  std::vector<std::size_t> order(where.Size());
  std::iota(order.begin(), order.end(), 0);
  auto at = [&](std::size_t k) {
    const double* d = where.Row(k);
    return std::array<double, 3>{ d[0], d[1], d[2] };
  };
  std::stable_sort(
    order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return at(x) < at(y); });
  for (std::size_t k = 1; k < order.size(); ++k)
  {
    if (at(order[k]) == at(order[k - 1]))
    {
      const std::int64_t previous = where.Keys[order[k - 1]];
      const auto found = standIn.find(previous);
      standIn[where.Keys[order[k]]] = found == standIn.end() ? previous : found->second;
    }
  }
  return standIn;
}

// The whole loop's keys in loop order, gathered over `group` from each process's (point,
// position) pairs.
std::vector<std::int64_t> LoopKeys(const std::vector<std::int64_t>& keys,
  const std::vector<std::pair<Index, Index>>& boundary, Index loopLength, const ProcessGroup& group)
{
  std::vector<std::int64_t> loopKeys(static_cast<std::size_t>(loopLength), -1);
  std::vector<std::int64_t> entries;
  for (const auto& [point, position] : boundary)
  {
    entries.insert(entries.end(), { position, keys[static_cast<std::size_t>(point)] });
  }
  const std::vector<std::int64_t> all = group.Gather(entries);
  for (std::size_t k = 0; 2 * k < all.size(); ++k)
  {
    if (all[2 * k] < 0 || all[2 * k] >= loopLength)
    {
      throw Error("a boundary position is out of range");
    }
    loopKeys[static_cast<std::size_t>(all[2 * k])] = all[2 * k + 1];
  }
  return loopKeys;
}
} // namespace

MeshlessParameterizationResult ParameterizeMeshless(const Points3& points, const Points3& normals,
  const std::vector<std::int64_t>& keys, const std::vector<std::pair<Index, Index>>& boundary,
  Index loopLength, const MeshlessParameterizationOptions& options, const ProcessGroup& group,
  const ProgressFunction& progress)
{
  if (keys.size() != points.size())
  {
    throw Error("the numbers of keys and points differ");
  }
  // Coincident samples would be neighbours with no direction between them. As serially, the
  // first at each position (in the order of the keys) stands in for the others, wherever they
  // are: the positions are gathered (the patch is small next to the cloud).
  const std::unordered_map<std::int64_t, std::int64_t> standIn = StandIns(points, keys, group);
  std::vector<LoopEntry> loop;
  if (standIn.empty())
  {
    for (const auto& entry : boundary)
    {
      loop.push_back({ entry.first, entry.second });
    }
    return ParameterizeDistinct(points, normals, keys, loop, loopLength, options, group, progress);
  }
  auto standInOf = [&](std::int64_t key) {
    const auto found = standIn.find(key);
    return found == standIn.end() ? key : found->second;
  };
  // the loop of the stand-ins (the whole loop's keys gathered): a position met twice in a row
  // is one loop point
  const std::vector<std::int64_t> loopKeys = LoopKeys(keys, boundary, loopLength, group);
  std::vector<std::int64_t> distinctLoop;
  for (std::int64_t key : loopKeys)
  {
    const std::int64_t s = standInOf(key);
    if (distinctLoop.empty() || distinctLoop.back() != s)
    {
      distinctLoop.push_back(s);
    }
  }
  if (distinctLoop.size() > 1 && distinctLoop.front() == distinctLoop.back())
  {
    distinctLoop.pop_back();
  }
  std::unordered_map<std::int64_t, Index> distinctPosition;
  for (std::size_t k = 0; k < distinctLoop.size(); ++k)
  {
    distinctPosition.emplace(distinctLoop[k], static_cast<Index>(k));
  }
  // this process's stand-ins (and points alone at their place) go to the solve
  std::vector<Index> compact(points.size(), -1);
  Points3 distinct, distinctNormals;
  std::vector<std::int64_t> distinctKeys;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (standInOf(keys[i]) != keys[i])
    {
      continue;
    }
    compact[i] = static_cast<Index>(distinct.size());
    const auto onLoop = distinctPosition.find(keys[i]);
    if (onLoop != distinctPosition.end())
    {
      loop.push_back({ compact[i], onLoop->second });
    }
    distinct.push_back(points[i]);
    if (!normals.empty())
    {
      distinctNormals.push_back(normals[i]);
    }
    distinctKeys.push_back(keys[i]);
  }
  MeshlessParameterizationOptions distinctOptions = options;
  for (auto& corner : distinctOptions.Corners)
  {
    if (corner >= 0)
    {
      corner = distinctPosition.at(standInOf(loopKeys[static_cast<std::size_t>(corner)]));
    }
  }
  const MeshlessParameterizationResult merged = ParameterizeDistinct(distinct, distinctNormals,
    distinctKeys, loop, static_cast<Index>(distinctLoop.size()), distinctOptions, group, progress);
  // the others take their stand-ins' parameters (from the process that has it); they are not
  // in the solved subset, their stand-ins are
  std::vector<double> values;
  for (std::size_t k = 0; k < distinct.size(); ++k)
  {
    values.insert(values.end(), { merged.UV[k].x(), merged.UV[k].y() });
  }
  std::vector<std::int64_t> wanted;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (compact[i] < 0)
    {
      wanted.push_back(standInOf(keys[i]));
    }
  }
  const std::vector<double> given = ValuesAtKeys(group, distinctKeys, values, 2, wanted);
  MeshlessParameterizationResult result = merged;
  result.UV.assign(points.size(), Vector2::Zero());
  result.Simplified.assign(points.size(), 0);
  for (std::size_t i = 0, c = 0; i < points.size(); ++i)
  {
    if (compact[i] >= 0)
    {
      result.UV[i] = merged.UV[static_cast<std::size_t>(compact[i])];
      result.Simplified[i] = merged.Simplified[static_cast<std::size_t>(compact[i])];
      continue;
    }
    result.UV[i] = Vector2(given[2 * c], given[2 * c + 1]);
    ++c;
  }
  // the corners back as positions of the whole loop: the first loop point at each
  for (auto& corner : result.Corners)
  {
    const std::int64_t key = distinctLoop[static_cast<std::size_t>(corner)];
    corner = static_cast<Index>(std::find_if(loopKeys.begin(), loopKeys.end(),
                                  [&](std::int64_t k) { return standInOf(k) == key; }) -
      loopKeys.begin());
  }
  return result;
}

} // namespace pointdetail
