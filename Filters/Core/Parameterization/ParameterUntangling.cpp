#include "ParameterUntangling.h"

#include "CoincidentPoints.h"
#include "Error.h"
#include "FoldOverCount.h"
#include "KdTree.h"
#include "PositionOrder.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

namespace pointdetail
{

namespace
{
double TurnOf(const Points2& uv, const std::array<Index, 3>& t)
{
  const Vector2 e = uv[t[1]] - uv[t[0]];
  const Vector2 f = uv[t[2]] - uv[t[0]];
  return e.x() * f.y() - e.y() * f.x();
}

// the faces turning against the majority (`sign` the majority's)
std::vector<std::size_t> Folded(
  const Points2& uv, const std::vector<std::array<Index, 3>>& triangles, double sign)
{
  std::vector<std::size_t> folded;
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    if (sign * TurnOf(uv, triangles[f]) < 0.0)
    {
      folded.push_back(f);
    }
  }
  return folded;
}

// Tutte steps around the folded triangles until none is left (or the passes run out)
template <typename Neighbors, typename FoldedTriangles>
void Untangle(Points2& uv, const Points3& points, Neighbors neighbors,
  const std::vector<char>& fixed, int maximumPasses, UntanglingReport& report,
  FoldedTriangles foldedTriangles, const std::array<double, 4>& bounds = { 0.0, 1.0, 0.0, 1.0 },
  int patience = 1 << 30)
{
  // a sliding vertex stays on the side of the rectangle it lies on, short of its corners
  const double tolerance = 1e-9 * std::max(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  auto slide = [&](const Vector2& at, const Vector2& to) {
    Vector2 kept = at;
    for (int c = 0; c < 2; ++c)
    {
      const double lo = bounds[2 * c], hi = bounds[2 * c + 1];
      const int other = 1 - c;
      const double margin = 1e-6 * (bounds[2 * other + 1] - bounds[2 * other]);
      if (std::abs(at[c] - lo) < tolerance || std::abs(at[c] - hi) < tolerance)
      {
        kept[other] =
          std::clamp(to[other], bounds[2 * other] + margin, bounds[2 * other + 1] - margin);
        return kept;
      }
    }
    return at; // not on a side: it stays
  };
  const std::size_t n = uv.size();
  std::vector<std::array<Index, 3>> folded = foldedTriangles(uv, std::vector<Index>{});
  report.Before = static_cast<Index>(folded.size());
  // the steps may trade a fold for another where the sampling is coarse: the best seen is kept
  Points2 best = uv;
  std::size_t fewest = folded.size();
  std::vector<char> inRegion(n, 0);
  std::vector<Index> region;
  // (a coarse sampling can trade folds for others pass after pass: `patience` passes without a
  // gain end it)
  int sinceBest = 0;
  for (; report.Passes < maximumPasses && !folded.empty() && sinceBest < patience;
       ++report.Passes, ++sinceBest)
  {
    // the free vertices of the folded faces and two rings around them
    for (Index v : region)
    {
      inRegion[v] = 0; // (the last pass's region only: a pass touches a few points of many)
    }
    region.clear();
    for (const auto& t : folded)
    {
      for (Index v : t)
      {
        if (!inRegion[v])
        {
          inRegion[v] = 1;
          region.push_back(v);
        }
      }
    }
    for (int ring = 0; ring < 2; ++ring)
    {
      const std::size_t end = region.size();
      for (std::size_t r = 0; r < end; ++r)
      {
        for (Index w : neighbors(region[r]))
        {
          if (!inRegion[w])
          {
            inRegion[w] = 1;
            region.push_back(w);
          }
        }
      }
    }
    for (Index v : region)
    {
      if (fixed[v] == 1)
      {
        continue;
      }
      Vector2 sum = Vector2::Zero();
      double total = 0.0;
      for (Index w : neighbors(v))
      {
        const double distance = (points[w] - points[v]).norm();
        if (distance > 0.0) // a duplicated vertex is no direction
        {
          sum += uv[w] / distance;
          total += 1.0 / distance;
        }
      }
      if (total > 0.0)
      {
        uv[v] = fixed[v] == 2 ? slide(uv[v], sum / total) : Vector2(sum / total);
      }
    }
    folded = foldedTriangles(uv, region);
    if (folded.size() < fewest)
    {
      fewest = folded.size();
      best = uv;
      sinceBest = -1;
    }
  }
  uv = best; // the start when no pass did better: a trade of one fold for another is no gain
  report.After = static_cast<Index>(fewest);
}

// The parameters of the free points (fixed 0) that make each the average of its mesh
// neighbours with weights 1 / length (symmetric: one sparse SPD solve), the others where they
// are. False when the system cannot be solved (a free part that reaches no fixed point).
bool TutteEmbedding(Points2& uv, const Points3& points,
  const std::vector<std::vector<Index>>& neighbors, const std::vector<char>& fixed)
{
  const std::size_t n = uv.size();
  std::vector<Index> unknown(n, -1);
  Index count = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (fixed[i] == 0 && !neighbors[i].empty())
    {
      unknown[i] = count++;
    }
  }
  if (count == 0)
  {
    return false;
  }
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d right = Eigen::MatrixX2d::Zero(count, 2);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Index row = unknown[i];
    if (row < 0)
    {
      continue;
    }
    double diagonal = 0.0;
    for (Index j : neighbors[i])
    {
      const double length = (points[static_cast<std::size_t>(j)] - points[i]).norm();
      const double w = length > 0.0 ? 1.0 / length : 0.0;
      diagonal += w;
      if (unknown[static_cast<std::size_t>(j)] >= 0)
      {
        entries.emplace_back(row, unknown[static_cast<std::size_t>(j)], -w);
      }
      else
      {
        right.row(row) += w * uv[static_cast<std::size_t>(j)].transpose();
      }
    }
    if (!(diagonal > 0.0))
    {
      return false;
    }
    entries.emplace_back(row, row, diagonal);
  }
  Eigen::SparseMatrix<double> system(count, count);
  system.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  if (solver.info() != Eigen::Success)
  {
    return false;
  }
  const Eigen::MatrixX2d solved = solver.solve(right);
  if (solver.info() != Eigen::Success || !solved.allFinite())
  {
    return false;
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (unknown[i] >= 0)
    {
      uv[i] = solved.row(unknown[i]).transpose();
    }
  }
  return true;
}

std::vector<std::array<Index, 3>> Faces(
  const std::vector<std::array<Index, 3>>& triangles, const std::vector<std::size_t>& which)
{
  std::vector<std::array<Index, 3>> faces;
  for (std::size_t f : which)
  {
    faces.push_back(triangles[f]);
  }
  return faces;
}
} // namespace

namespace
{
UntanglingReport UntangleOverMeshInOrder(Points2& uv, const Points3& points,
  const std::vector<std::array<Index, 3>>& faces, const std::vector<char>& fixed,
  const std::array<double, 4>& bounds, int maximumPasses)
{
  const std::size_t n = uv.size();
  if (points.size() != n || fixed.size() != n)
  {
    throw Error("untangling needs one point and one fixed flag per parameter");
  }
  for (const auto& t : faces)
  {
    for (Index v : t)
    {
      if (v < 0 || static_cast<std::size_t>(v) >= n)
      {
        throw Error("a face refers to point " + std::to_string(v) + " of " + std::to_string(n));
      }
    }
  }
  // Coincident points (a mesh with a point per face corner) are one vertex, the first of them:
  // the faces join there, it is fixed or slides if one of them does, and the others follow it.
  const std::vector<Index> first = FirstAtSamePosition(points);
  std::vector<char> held = fixed;
  bool coincident = false;
  for (std::size_t i = 0; i < n; ++i)
  {
    coincident = coincident || first[i] != static_cast<Index>(i);
    char& f = held[static_cast<std::size_t>(first[i])];
    f = f == 1 || fixed[i] == 1 ? 1 : (f == 2 || fixed[i] == 2 ? 2 : 0);
  }
  // the steps are taken in the order of the faces: one order, whatever the order of the cells
  // (a mesh split over processes gathers them in another)
  std::vector<std::array<Index, 3>> triangles;
  for (auto t : faces)
  {
    for (Index& v : t)
    {
      v = first[static_cast<std::size_t>(v)];
    }
    if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0])
    {
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
      triangles.push_back(t);
    }
  }
  std::sort(triangles.begin(), triangles.end());
  auto follow = [&]() {
    for (std::size_t i = 0; coincident && i < n; ++i)
    {
      uv[i] = uv[static_cast<std::size_t>(first[i])];
    }
  };
  Index counterClockwise = 0, clockwise = 0;
  for (const auto& t : triangles)
  {
    const double turn = TurnOf(uv, t);
    counterClockwise += turn > 0.0;
    clockwise += turn < 0.0;
  }
  const double sign = counterClockwise >= clockwise ? 1.0 : -1.0;
  UntanglingReport report;
  report.Triangles = static_cast<Index>(triangles.size());
  if (Folded(uv, triangles, sign).empty())
  {
    return report;
  }
  const std::vector<char>& fixedVertices = held;
  // the mesh's neighbours of every point
  std::vector<std::vector<Index>> neighbors(n);
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      neighbors[t[k]].push_back(t[(k + 1) % 3]);
      neighbors[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  for (auto& list : neighbors)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  Untangle(
    uv, points, [&](Index v) -> const std::vector<Index>& { return neighbors[v]; }, fixedVertices,
    maximumPasses, report,
    [&](const Points2& current, const std::vector<Index>&) {
      return Faces(triangles, Folded(current, triangles, sign));
    },
    bounds);
  if (report.After > 0)
  {
    // What the local steps leave: Tutte's embedding of the whole mesh, the loop where it is
    // (one-to-one when the faces make a disk bounded by the loop), kept when it folds less.
    // (A part of the faces that reaches the loop by one vertex only collapses onto it: faces
    // without area count as folded here.)
    Points2 tutte = uv;
    auto spoilt = [&](const Points2& at) {
      return std::count_if(triangles.begin(), triangles.end(),
        [&](const std::array<Index, 3>& t) { return !(sign * TurnOf(at, t) > 1e-14); });
    };
    if (TutteEmbedding(tutte, points, neighbors, fixedVertices) && spoilt(tutte) < spoilt(uv))
    {
      const Index left = static_cast<Index>(Folded(tutte, triangles, sign).size());
      if (left <= report.After)
      {
        uv = tutte;
        report.After = left;
      }
    }
  }
  follow();
  return report;
}

// Eight typical neighbour distances (the median, over a sample, of the distance to the
// `neighbours` nearest): the longest edge of a triangle worth checking (the triangles across
// the rectangle's corners join far points).
double LongestCheckedEdge(const KdTree3& tree, const Points3& points, int neighbors)
{
  const std::size_t n = points.size();
  std::vector<KdTree3::Neighbor> found;
  std::vector<double> reach;
  const std::size_t step = std::max<std::size_t>(1, n / 256);
  for (std::size_t i = 0; i < n; i += step)
  {
    tree.KNearest(points[i], static_cast<std::size_t>(neighbors) + 1, found);
    for (std::size_t k = 1; k < found.size(); ++k)
    {
      reach.push_back(std::sqrt(found[k].SquaredDistance));
    }
  }
  std::nth_element(
    reach.begin(), reach.begin() + static_cast<std::ptrdiff_t>(reach.size() / 2), reach.end());
  return reach.empty() ? 0.0 : 8.0 * reach[reach.size() / 2];
}

// The folds, looked for in windows of the parameter domain, each triangulated with the points
// around it (its triangles, well inside, are the whole triangulation's there): cells of about a
// thousand points, in blocks at first, then only the cells about the points a pass moved
// (elsewhere nothing changed). A million points are never triangulated at once.
class WindowedFolds
{
public:
  WindowedFolds(
    const Points3& points, const Points3& normals, const Points2& uv, double maximumEdge)
    : Points(points)
    , Normals(normals)
    , MaximumEdge(maximumEdge)
    , Low(uv.front())
    , High(uv.front())
  {
    const std::size_t n = uv.size();
    for (const Vector2& p : uv)
    {
      this->Low = this->Low.cwiseMin(p);
      this->High = this->High.cwiseMax(p);
    }
    this->Cells = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(n) / 1000.0)));
    this->Size = ((this->High - this->Low) / this->Cells).cwiseMax(Vector2::Constant(1e-300));
    this->Pad =
      6.0 * std::sqrt(std::max((this->High - this->Low).prod(), 1e-300) / static_cast<double>(n));
    this->FoldsOfCell.resize(static_cast<std::size_t>(this->Cells * this->Cells));
    this->PointsOfCell.resize(this->FoldsOfCell.size());
  }

  /// The folded triangles at `current`, after the points `moved` (all of them the first time),
  /// in a fixed order; counts the triangles checked in `checked` the first time.
  std::vector<std::array<Index, 3>> Folded(
    const Points2& current, const std::vector<Index>& moved, Index& checked)
  {
    if (!this->Searched || !moved.empty())
    {
      this->FilePoints(current);
    }
    if (!this->Searched)
    {
      this->Searched = true;
      const int block = 7; // cells a side: windows of about 50,000 points
      for (int y = 0; y < this->Cells; y += block)
      {
        for (int x = 0; x < this->Cells; x += block)
        {
          checked += this->Search(current, x, std::min(this->Cells, x + block) - 1, y,
            std::min(this->Cells, y + block) - 1);
        }
      }
    }
    else
    {
      const std::vector<char> touched = this->Touched(current, moved);
      for (int c = 0; c < this->Cells * this->Cells; ++c)
      {
        if (touched[static_cast<std::size_t>(c)])
        {
          this->Search(current, c % this->Cells, c % this->Cells, c / this->Cells, c / this->Cells);
        }
      }
    }
    std::vector<std::array<Index, 3>> all;
    for (const auto& list : this->FoldsOfCell)
    {
      all.insert(all.end(), list.begin(), list.end());
    }
    std::sort(all.begin(), all.end());
    return all;
  }

private:
  std::array<int, 2> CellOf(const Vector2& p) const
  {
    const int x =
      std::clamp(static_cast<int>((p.x() - this->Low.x()) / this->Size.x()), 0, this->Cells - 1);
    const int y =
      std::clamp(static_cast<int>((p.y() - this->Low.y()) / this->Size.y()), 0, this->Cells - 1);
    return { x, y };
  }

  std::size_t CellIndex(const Vector2& p) const
  {
    const auto c = this->CellOf(p);
    return static_cast<std::size_t>(c[0] + c[1] * this->Cells);
  }

  void FilePoints(const Points2& current)
  {
    for (auto& list : this->PointsOfCell)
    {
      list.clear();
    }
    for (std::size_t i = 0; i < current.size(); ++i)
    {
      this->PointsOfCell[this->CellIndex(current[i])].push_back(static_cast<Index>(i));
    }
  }

  // the cells of the moved points and their neighbours, and those of the folds they had
  std::vector<char> Touched(const Points2& current, const std::vector<Index>& moved) const
  {
    std::vector<char> touched(this->FoldsOfCell.size(), 0);
    std::vector<char> isMoved(current.size(), 0);
    for (Index v : moved)
    {
      isMoved[static_cast<std::size_t>(v)] = 1;
    }
    for (std::size_t c = 0; c < this->FoldsOfCell.size(); ++c)
    {
      for (const auto& t : this->FoldsOfCell[c])
      {
        touched[c] = touched[c] || isMoved[t[0]] || isMoved[t[1]] || isMoved[t[2]];
      }
    }
    for (Index v : moved)
    {
      const auto c = this->CellOf(current[static_cast<std::size_t>(v)]);
      for (int y = std::max(0, c[1] - 1); y <= std::min(this->Cells - 1, c[1] + 1); ++y)
      {
        for (int x = std::max(0, c[0] - 1); x <= std::min(this->Cells - 1, c[0] + 1); ++x)
        {
          touched[static_cast<std::size_t>(x + y * this->Cells)] = 1;
        }
      }
    }
    return touched;
  }

  // the folds of the cells [x0, x1] x [y0, y1], filed by cell; returns the triangles checked
  Index Search(const Points2& current, int x0, int x1, int y0, int y1)
  {
    const Vector2& lo = this->Low;
    const Vector2& hi = this->High;
    const Vector2& size = this->Size;
    const int cells = this->Cells;
    const std::array<double, 4> window{ lo.x() + x0 * size.x(),
      x1 + 1 == cells ? hi.x() + 1.0 : lo.x() + (x1 + 1) * size.x(), lo.y() + y0 * size.y(),
      y1 + 1 == cells ? hi.y() + 1.0 : lo.y() + (y1 + 1) * size.y() };
    const double pad = this->Pad;
    const auto from = this->CellOf(Vector2(window[0] - pad, window[2] - pad));
    const auto to = this->CellOf(Vector2(window[1] + pad, window[3] + pad));
    std::vector<Index> near;
    Points3 nearPoints, nearNormals;
    Points2 nearUV;
    for (int y = from[1]; y <= to[1]; ++y)
    {
      for (int x = from[0]; x <= to[0]; ++x)
      {
        for (Index i : this->PointsOfCell[static_cast<std::size_t>(x + y * cells)])
        {
          const Vector2& p = current[static_cast<std::size_t>(i)];
          if (p.x() >= window[0] - pad && p.x() < window[1] + pad && p.y() >= window[2] - pad &&
            p.y() < window[3] + pad)
          {
            near.push_back(i);
            nearPoints.push_back(this->Points[static_cast<std::size_t>(i)]);
            nearNormals.push_back(this->Normals[static_cast<std::size_t>(i)]);
            nearUV.push_back(p);
          }
        }
      }
    }
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        this->FoldsOfCell[static_cast<std::size_t>(x + y * cells)].clear();
      }
    }
    Index checked = 0;
    if (near.size() < 3)
    {
      return checked;
    }
    for (auto t :
      FlippedTriangles(nearPoints, nearNormals, nearUV, this->MaximumEdge, &checked, &window))
    {
      for (Index& v : t)
      {
        v = near[static_cast<std::size_t>(v)];
      }
      this->FoldsOfCell[this->CellIndex((current[t[0]] + current[t[1]] + current[t[2]]) / 3.0)]
        .push_back(t);
    }
    return checked;
  }

  const Points3& Points;
  const Points3& Normals;
  double MaximumEdge;
  Vector2 Low, High, Size;
  int Cells = 1;
  double Pad = 0.0;
  bool Searched = false;
  std::vector<std::vector<std::array<Index, 3>>> FoldsOfCell;
  std::vector<std::vector<Index>> PointsOfCell; // where they are now
};

UntanglingReport UntangleOverPointsInOrder(Points2& uv, const Points3& points,
  const Points3& normals, const std::vector<char>& fixed, int neighbors, double maximumEdge,
  const std::array<double, 4>& bounds, int maximumPasses)
{
  const std::size_t n = uv.size();
  if (points.size() != n || normals.size() != n || fixed.size() != n)
  {
    throw Error("untangling needs one point, one normal and one fixed flag per parameter");
  }
  UntanglingReport report;
  if (n < 4)
  {
    return report;
  }
  // the points' tree, built once when first needed (for the typical spacing, or the steps)
  std::optional<KdTree3> built;
  auto tree = [&]() -> const KdTree3& {
    if (!built)
    {
      built.emplace(points);
    }
    return *built;
  };
  if (!(maximumEdge > 0.0))
  {
    maximumEdge = LongestCheckedEdge(tree(), points, neighbors);
  }
  WindowedFolds windows(points, normals, uv, maximumEdge);
  auto folded = [&](const Points2& current, const std::vector<Index>& moved) {
    return windows.Folded(current, moved, report.Triangles);
  };
  if (folded(uv, {}).empty())
  {
    return report; // the neighbour graph is only built where there is something to undo
  }
  // the nearest points in 3D of those the steps reach, found as they are reached
  const KdTree3& nearestTree = tree();
  std::vector<std::vector<Index>> lists(n);
  std::vector<char> listed(n, 0);
  std::vector<KdTree3::Neighbor> found;
  auto nearest = [&](Index v) -> const std::vector<Index>& {
    if (!listed[v])
    {
      listed[v] = 1;
      nearestTree.KNearest(points[v], static_cast<std::size_t>(neighbors) + 1, found);
      for (const auto& f : found)
      {
        if (f.Index != v)
        {
          lists[v].push_back(f.Index);
        }
      }
    }
    return lists[v];
  };
  // (a pass over a million points costs a tenth of a second or more: five without a gain end it)
  Untangle(uv, points, nearest, fixed, maximumPasses, report, folded, bounds, 5);
  return report;
}

// The points in the order of their positions (coincident ones by index): the passes visit the
// points in this order, so that the result follows the geometry, not the numbering.
std::vector<Index> PositionOrder(const Points3& points)
{
  std::vector<Index> order(points.size());
  std::iota(order.begin(), order.end(), Index(0));
  std::sort(
    order.begin(), order.end(), [&](Index a, Index b) { return LowerByPosition(points, a, b); });
  return order;
}

template <typename T>
std::vector<T> InOrder(const std::vector<T>& values, const std::vector<Index>& order)
{
  std::vector<T> result;
  result.reserve(order.size());
  for (const Index i : order)
  {
    result.push_back(values[static_cast<std::size_t>(i)]);
  }
  return result;
}

template <typename T>
void Restore(std::vector<T>& values, const std::vector<T>& ordered, const std::vector<Index>& order)
{
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    values[static_cast<std::size_t>(order[k])] = ordered[k];
  }
}

} // namespace

UntanglingReport UntangleOverMesh(Points2& uv, const Points3& points,
  const std::vector<std::array<Index, 3>>& faces, const std::vector<char>& fixed,
  const std::array<double, 4>& bounds, int maximumPasses)
{
  const bool valid = points.size() == uv.size() && fixed.size() == uv.size() &&
    std::all_of(faces.begin(), faces.end(), [&](const std::array<Index, 3>& f) {
      return std::all_of(
        f.begin(), f.end(), [&](Index v) { return v >= 0 && v < static_cast<Index>(uv.size()); });
    });
  if (!valid)
  {
    return UntangleOverMeshInOrder(
      uv, points, faces, fixed, bounds, maximumPasses); // (which says what is wrong)
  }
  const std::vector<Index> order = PositionOrder(points);
  std::vector<Index> rank(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    rank[static_cast<std::size_t>(order[k])] = static_cast<Index>(k);
  }
  std::vector<std::array<Index, 3>> ranked;
  ranked.reserve(faces.size());
  for (const auto& f : faces)
  {
    ranked.push_back({ rank[static_cast<std::size_t>(f[0])], rank[static_cast<std::size_t>(f[1])],
      rank[static_cast<std::size_t>(f[2])] });
  }
  Points2 ordered = InOrder(uv, order);
  const UntanglingReport report = UntangleOverMeshInOrder(
    ordered, InOrder(points, order), ranked, InOrder(fixed, order), bounds, maximumPasses);
  Restore(uv, ordered, order);
  return report;
}

UntanglingReport UntangleOverPoints(Points2& uv, const Points3& points, const Points3& normals,
  const std::vector<char>& fixed, int neighbors, double maximumEdge,
  const std::array<double, 4>& bounds, int maximumPasses)
{
  if (points.size() != uv.size() || normals.size() != uv.size() || fixed.size() != uv.size())
  {
    return UntangleOverPointsInOrder(
      uv, points, normals, fixed, neighbors, maximumEdge, bounds, maximumPasses);
  }
  const std::vector<Index> order = PositionOrder(points);
  Points2 ordered = InOrder(uv, order);
  const UntanglingReport report = UntangleOverPointsInOrder(ordered, InOrder(points, order),
    InOrder(normals, order), InOrder(fixed, order), neighbors, maximumEdge, bounds, maximumPasses);
  Restore(uv, ordered, order);
  return report;
}

} // namespace pointdetail
