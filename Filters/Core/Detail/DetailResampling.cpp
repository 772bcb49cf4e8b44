#include "DetailResampling.h"

#include "DelaunayTriangulation2.h"
#include "DetailExtraction.h"
#include "Error.h"
#include "KdTree.h"
#include "Parallel.h"
#include "SpatialHash.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_set>
#include <utility>

namespace pointdetail
{

void DetailResamplingResult::Terms(
  std::size_t k, IndexList& points, std::vector<double>& weights) const
{
  points.clear();
  weights.clear();
  if (k < this->Kept)
  {
    points.push_back(this->InputIds[k]);
    weights.push_back(1.0);
    return;
  }
  for (std::size_t t = this->TermOffsets[k - this->Kept]; t < this->TermOffsets[k - this->Kept + 1];
       ++t)
  {
    points.push_back(this->TermPoints[t]);
    weights.push_back(this->TermWeights[t]);
  }
}

namespace
{
using Terms = std::vector<std::pair<Index, double>>;

// a sample of the working set: a kept input point or an inserted one
struct Node
{
  Vector2 UV;
  Vector3 Detail;
  Vector3 NormalCoefficients;
  Vector3 Deformed; // the point on the deformed surface
  double Target;    // the original sampling's local edge length here
  double Spacing;   // and its shortest edge (its distance to the nearest other point)
  bool InRegion;    // in the deformed region (inserted points always are)
  Terms From;       // as input points
};

Terms Average(const Terms& a, const Terms& b)
{
  Terms merged;
  merged.reserve(a.size() + b.size());
  for (const auto& t : a)
  {
    merged.emplace_back(t.first, 0.5 * t.second);
  }
  for (const auto& t : b)
  {
    merged.emplace_back(t.first, 0.5 * t.second);
  }
  std::sort(merged.begin(), merged.end());
  Terms result;
  for (const auto& t : merged)
  {
    if (!result.empty() && result.back().first == t.first)
    {
      result.back().second += t.second;
    }
    else
    {
      result.push_back(t);
    }
  }
  return result;
}

void Check(const BSplineLattice& original, const BSplineLattice& deformed, const Points2& uv,
  const Points3& detail, const Points3& normalCoefficients)
{
  if (!original.IsValid() || !deformed.IsValid())
  {
    throw Error("a base surface lattice is invalid (empty domain or non-finite control points)");
  }
  if (!original.SameShape(deformed))
  {
    throw Error("the original and the deformed lattice differ in shape: resampling compares one "
                "edit of one lattice");
  }
  if (detail.size() != uv.size() ||
    (!normalCoefficients.empty() && normalCoefficients.size() != uv.size()))
  {
    throw Error("the points have " + std::to_string(uv.size()) + " parameters but " +
      std::to_string(detail.size()) + " details");
  }
  for (std::size_t i = 0; i < uv.size(); ++i)
  {
    if (!uv[i].allFinite() || !detail[i].allFinite())
    {
      throw Error("point " + std::to_string(i) + " has a NaN or infinite parameter or detail");
    }
  }
}

// Which points the edit moves (carried by a control point that changed: the spans whose 4 x 4
// support holds one) and which the resampling looks at (those and one span around them, for
// the triangles across the region's border).
struct Regions
{
  std::vector<char> Deformed;
  std::vector<char> Working;
};

Regions FindRegions(
  const BSplineLattice& original, const BSplineLattice& deformed, const Points2& uv)
{
  const int m = original.SpansU(), n = original.SpansV();
  auto at = [m](int a, int b) {
    return static_cast<std::size_t>(a) + static_cast<std::size_t>(b) * static_cast<std::size_t>(m);
  };
  std::vector<char> moved(at(0, n), 0), near(at(0, n), 0);
  for (int j = 0; j < original.SizeV(); ++j)
  {
    for (int i = 0; i < original.SizeU(); ++i)
    {
      if (original(i, j) == deformed(i, j))
      {
        continue;
      }
      // control point (i, j) (storage indices) carries the spans (i - 3 .. i, j - 3 .. j)
      for (int b = std::max(0, j - 4); b <= std::min(n - 1, j + 1); ++b)
      {
        for (int a = std::max(0, i - 4); a <= std::min(m - 1, i + 1); ++a)
        {
          near[at(a, b)] = 1;
          if (a >= i - 3 && a <= i && b >= j - 3 && b <= j)
          {
            moved[at(a, b)] = 1;
          }
        }
      }
    }
  }
  Regions regions;
  regions.Deformed.assign(uv.size(), 0);
  regions.Working.assign(uv.size(), 0);
  ParallelFor(0, uv.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      const LatticeSpan span = original.Locate(uv[i].x(), uv[i].y());
      regions.Deformed[i] = moved[at(span.I, span.J)];
      regions.Working[i] = near[at(span.I, span.J)];
    }
  });
  return regions;
}

void Triangulate(
  const std::vector<Node>& nodes, const IndexList& which, DelaunayTriangulation2& mesh)
{
  // the same triangulation whatever the order of the input (see TriangulateParameters)
  Points2 uv(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k)
  {
    uv[k] = nodes[k].UV;
  }
  TriangulateParameters(uv, mesh, &which);
}

// The original sampling's local edge length at every node: its longest Delaunay edge on the
// original surface (`before`), and its spacing: its shortest (zero-length edges, between a
// scan's duplicated vertices, do not count). A node at the parameter of another (a duplicated
// scan vertex) is no vertex of its own and takes the lengths of the one it coincides with; no
// length is let fall far below the typical one, so that refinement ends.
void SetTargets(std::vector<Node>& nodes, const Points3& before, const DelaunayTriangulation2& mesh)
{
  for (auto& m : nodes)
  {
    m.Spacing = std::numeric_limits<double>::infinity();
  }
  for (auto e = mesh.finite_edges_begin(); e != mesh.finite_edges_end(); ++e)
  {
    const auto a = static_cast<std::size_t>(e->first->vertex(mesh.cw(e->second))->info());
    const auto b = static_cast<std::size_t>(e->first->vertex(mesh.ccw(e->second))->info());
    const double length = (before[a] - before[b]).norm();
    for (const std::size_t k : { a, b })
    {
      nodes[k].Target = std::max(nodes[k].Target, length);
      if (length > 0.0)
      {
        nodes[k].Spacing = std::min(nodes[k].Spacing, length);
      }
    }
  }
  std::vector<double> targets;
  targets.reserve(nodes.size());
  for (auto& m : nodes)
  {
    if (m.Target == 0.0)
    {
      const auto v = mesh.nearest_vertex(DelaunayKernel::Point_2(m.UV.x(), m.UV.y()));
      if (v != nullptr)
      {
        m.Target = nodes[static_cast<std::size_t>(v->info())].Target;
        m.Spacing = nodes[static_cast<std::size_t>(v->info())].Spacing;
      }
    }
    if (!std::isfinite(m.Spacing))
    {
      m.Spacing = 0.0;
    }
    targets.push_back(m.Target);
  }
  if (!targets.empty())
  {
    std::nth_element(targets.begin(), targets.begin() + targets.size() / 2, targets.end());
    const double floor = 0.25 * targets[targets.size() / 2];
    for (auto& m : nodes)
    {
      m.Target = std::max(m.Target, floor);
    }
  }
}

// Thinning, greedily in input order: a kept point of the deformed region drops the region's
// points the edit pushed closer to it than ThinningRatio times its original spacing (the
// input's own duplicates stay). Returns the dropped flags.
std::vector<char> Thin(
  const std::vector<Node>& nodes, const Points3& before, double ratio, std::size_t& thinned)
{
  std::vector<char> dropped(nodes.size(), 0);
  IndexList inRegion;
  Points3 deformed;
  for (std::size_t k = 0; k < nodes.size(); ++k)
  {
    if (nodes[k].InRegion)
    {
      inRegion.push_back(static_cast<Index>(k));
      deformed.push_back(nodes[k].Deformed);
    }
  }
  if (!(ratio > 0.0) || inRegion.empty())
  {
    return dropped;
  }
  const KdTree<3> deformedTree(deformed);
  std::vector<KdTree<3>::Neighbor> found;
  // the greedy thinning in the order of the parameters, whatever the order of the input
  std::vector<std::size_t> order(inRegion.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    const Vector2& a = nodes[static_cast<std::size_t>(inRegion[x])].UV;
    const Vector2& b = nodes[static_cast<std::size_t>(inRegion[y])].UV;
    return std::make_pair(a.x(), a.y()) < std::make_pair(b.x(), b.y());
  });
  for (const std::size_t r : order)
  {
    const auto k = static_cast<std::size_t>(inRegion[r]);
    if (dropped[k])
    {
      continue;
    }
    deformedTree.Radius(deformed[r], ratio * nodes[k].Spacing, found);
    for (const auto& f : found)
    {
      const auto m = static_cast<std::size_t>(inRegion[static_cast<std::size_t>(f.Index)]);
      const bool pushedTogether =
        std::sqrt(f.SquaredDistance) < ratio * (before[m] - before[k]).norm();
      if (m != k && !dropped[m] && pushedTogether)
      {
        dropped[m] = 1;
        ++thinned;
      }
    }
  }
  return dropped;
}

// whether a sample of `mesh` near `uv` lies within `clearance` of `p` on the deformed surface:
// the vertex nearest in the parameter domain and its ring
bool Crowded(const DelaunayTriangulation2& mesh, DelaunayTriangulation2::Face_handle hint,
  const std::vector<Node>& nodes, const Vector2& uv, const Vector3& p, double clearance)
{
  const DelaunayKernel::Point_2 at(uv.x(), uv.y());
  auto nearest = mesh.nearest_vertex(at, hint);
  if (nearest == nullptr)
  {
    return false;
  }
  // A midpoint is as near to both ends of its edge: which one the walk from `hint` returns
  // depends on the walk (CGAL's point location is randomized), so equally near neighbours are
  // decided by position, and the rings checked below are the same run after run.
  const double nearestDistance = CGAL::squared_distance(nearest->point(), at);
  auto tied = mesh.incident_vertices(nearest);
  const auto firstTied = tied;
  if (tied != nullptr)
  {
    do
    {
      if (!mesh.is_infinite(tied) && CGAL::squared_distance(tied->point(), at) == nearestDistance &&
        tied->point() < nearest->point())
      {
        nearest = tied;
      }
    } while (++tied != firstTied);
  }
  auto close = [&](DelaunayTriangulation2::Vertex_handle v) {
    return !mesh.is_infinite(v) &&
      (nodes[static_cast<std::size_t>(v->info())].Deformed - p).squaredNorm() <
      clearance * clearance;
  };
  if (close(nearest))
  {
    return true;
  }
  auto ring = mesh.incident_vertices(nearest);
  const auto first = ring;
  if (ring != nullptr)
  {
    do
    {
      if (close(ring))
      {
        return true;
      }
    } while (++ring != first);
  }
  return false;
}

// Insertion: the midpoint of every edge the deformation stretched beyond the original local
// length, pass after pass. Where the surface is stretched one way and compressed the other,
// the points beside an edge already fill it, and two midpoints of one triangle may fall close
// together: a midpoint is inserted only if no sample, old or new, lies within the thinning
// distance.
void Refine(std::vector<Node>& nodes, DelaunayTriangulation2& mesh, const BSplineLattice& deformed,
  const DetailResamplingOptions& options, std::size_t limit, const ProgressFunction& progress)
{
  const std::size_t first = nodes.size();
  double largest = 0.0;
  for (const auto& m : nodes)
  {
    largest = std::max(largest, m.Target);
  }
  const double ratio = std::max(options.ThinningRatio, 0.3); // some clearance even without thinning
  // After the first pass only the edges at the new vertices can change: elsewhere an edge
  // that was not stretched still is not, and one that was crowded still is.
  std::vector<DelaunayTriangulation2::Vertex_handle> fresh;
  for (int pass = 0; pass < options.MaximumPasses; ++pass)
  {
    struct Edge
    {
      std::size_t A, B;
      DelaunayTriangulation2::Face_handle Face; // where to start looking for its neighbours
    };
    std::vector<Edge> stretched;
    auto consider = [&](DelaunayTriangulation2::Face_handle face, int i) {
      const auto va = face->vertex(mesh.cw(i)), vb = face->vertex(mesh.ccw(i));
      if (mesh.is_infinite(va) || mesh.is_infinite(vb))
      {
        return;
      }
      const auto a = static_cast<std::size_t>(va->info());
      const auto b = static_cast<std::size_t>(vb->info());
      if ((nodes[a].InRegion || nodes[b].InRegion) &&
        (nodes[a].Deformed - nodes[b].Deformed).norm() >
          options.InsertionRatio * std::max(nodes[a].Target, nodes[b].Target))
      {
        stretched.push_back({ a, b, face });
      }
    };
    if (pass == 0)
    {
      for (auto e = mesh.finite_edges_begin(); e != mesh.finite_edges_end(); ++e)
      {
        consider(e->first, e->second);
      }
    }
    else
    {
      // an edge between two fresh vertices is met from both: count it once
      std::unordered_set<std::uint64_t> seen;
      for (const auto& v : fresh)
      {
        auto e = mesh.incident_edges(v);
        const auto stop = e;
        do
        {
          if (mesh.is_infinite(*e))
          {
            continue;
          }
          const auto a = static_cast<std::uint64_t>(e->first->vertex(mesh.cw(e->second))->info());
          const auto b = static_cast<std::uint64_t>(e->first->vertex(mesh.ccw(e->second))->info());
          if (seen.insert(std::min(a, b) * (std::uint64_t(1) << 32) + std::max(a, b)).second)
          {
            consider(e->first, e->second);
          }
        } while (++e != stop);
      }
    }
    // in the order of the midpoints' parameters, not of the triangulation's storage (which
    // depends on how CGAL shuffled the insertion) nor of the input (split over processes and
    // gathered, it comes in another order): the greedy choice below then gives one result
    auto midpoint = [&](const auto& edge) {
      const Vector2 m = nodes[edge.A].UV + nodes[edge.B].UV;
      return std::make_pair(m.x(), m.y());
    };
    std::sort(stretched.begin(), stretched.end(),
      [&](const auto& x, const auto& y) { return midpoint(x) < midpoint(y); });
    SpatialHash accepted(ratio * largest);
    std::vector<Node> added;
    for (const auto& edge : stretched)
    {
      const std::size_t a = edge.A, b = edge.B;
      Node m;
      m.UV = 0.5 * (nodes[a].UV + nodes[b].UV);
      m.Detail = 0.5 * (nodes[a].Detail + nodes[b].Detail);
      m.NormalCoefficients = 0.5 * (nodes[a].NormalCoefficients + nodes[b].NormalCoefficients);
      m.Deformed = ReconstructPoint(deformed, m.UV, m.Detail);
      m.Target = 0.5 * (nodes[a].Target + nodes[b].Target);
      m.Spacing = 0.5 * (nodes[a].Spacing + nodes[b].Spacing);
      m.InRegion = true;
      const double clearance = ratio * m.Target;
      if (Crowded(mesh, edge.Face, nodes, m.UV, m.Deformed, clearance) ||
        accepted.AnyWithin(m.Deformed, clearance))
      {
        continue;
      }
      accepted.Add(m.Deformed);
      m.From = Average(nodes[a].From, nodes[b].From);
      added.push_back(std::move(m));
    }
    if (added.empty())
    {
      break;
    }
    if (nodes.size() - first + added.size() > limit)
    {
      throw Error("resampling would insert more than " + std::to_string(limit) +
        " points: the edit stretches the surface far beyond its sampling (raise MaximumGrowth if "
        "meant)");
    }
    fresh.clear();
    for (auto& m : added)
    {
      const std::size_t vertices = mesh.number_of_vertices();
      const auto vertex = mesh.insert(DelaunayKernel::Point_2(m.UV.x(), m.UV.y()));
      if (mesh.number_of_vertices() == vertices)
      {
        continue; // at the parameter of a sample already there
      }
      vertex->info() = static_cast<Index>(nodes.size());
      nodes.push_back(std::move(m));
      fresh.push_back(vertex);
    }
    if (progress)
    {
      progress(0.3 + 0.6 * (pass + 1) / options.MaximumPasses);
    }
  }
}
} // namespace

DetailResamplingResult ResampleDetail(const BSplineLattice& original,
  const BSplineLattice& deformed, const Points2& uv, const Points3& detail,
  const Points3& normalCoefficients, const DetailResamplingOptions& options,
  const ProgressFunction& progress)
{
  Check(original, deformed, uv, detail, normalCoefficients);
  const std::size_t n = uv.size();
  const Regions regions = FindRegions(original, deformed, uv);
  DetailResamplingResult result;
  result.DeformedPoints =
    static_cast<std::size_t>(std::count(regions.Deformed.begin(), regions.Deformed.end(), 1));

  // the working set, as sampled before and after the edit
  std::vector<Node> nodes;
  IndexList working; // the input index of each of the first nodes
  Points3 before;
  for (std::size_t i = 0; i < n && result.DeformedPoints > 0; ++i)
  {
    if (regions.Working[i])
    {
      const Vector3 c = normalCoefficients.empty() ? Vector3::Zero() : normalCoefficients[i];
      nodes.push_back({ uv[i], detail[i], c, ReconstructPoint(deformed, uv[i], detail[i]), 0.0, 0.0,
        regions.Deformed[i] != 0, { { static_cast<Index>(i), 1.0 } } });
      working.push_back(static_cast<Index>(i));
      before.push_back(ReconstructPoint(original, uv[i], detail[i]));
    }
  }
  if (progress)
  {
    progress(0.1);
  }
  // one triangulation of the working set: the original sampling's lengths, then (without the
  // thinned points) the mesh the refinement splits
  IndexList all(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k)
  {
    all[k] = static_cast<Index>(k);
  }
  DelaunayTriangulation2 mesh;
  Triangulate(nodes, all, mesh);
  SetTargets(nodes, before, mesh);
  const std::vector<char> dropped = Thin(nodes, before, options.ThinningRatio, result.Thinned);
  if (result.Thinned > 0)
  {
    std::vector<DelaunayTriangulation2::Vertex_handle> gone;
    for (auto v = mesh.finite_vertices_begin(); v != mesh.finite_vertices_end(); ++v)
    {
      if (dropped[static_cast<std::size_t>(v->info())])
      {
        gone.push_back(v);
      }
    }
    for (auto v : gone)
    {
      mesh.remove(v);
    }
  }
  if (progress)
  {
    progress(0.3);
  }
  const std::size_t firstInserted = nodes.size();
  Refine(nodes, mesh, deformed, options,
    static_cast<std::size_t>(options.MaximumGrowth * static_cast<double>(result.DeformedPoints)),
    progress);
  result.Inserted = nodes.size() - firstInserted;

  // the output: the kept input points in their order, then the inserted ones
  std::vector<char> removed(n, 0);
  for (std::size_t k = 0; k < firstInserted; ++k)
  {
    removed[static_cast<std::size_t>(working[k])] = dropped[k];
  }
  result.Kept = n - result.Thinned;
  const std::size_t total = result.Kept + result.Inserted;
  result.UV.reserve(total);
  result.Detail.reserve(total);
  result.NormalCoefficients.reserve(normalCoefficients.empty() ? 0 : total);
  result.InputIds.reserve(total);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!removed[i])
    {
      result.UV.push_back(uv[i]);
      result.Detail.push_back(detail[i]);
      if (!normalCoefficients.empty())
      {
        result.NormalCoefficients.push_back(normalCoefficients[i]);
      }
      result.InputIds.push_back(static_cast<Index>(i));
    }
  }
  result.TermOffsets.push_back(0);
  for (std::size_t k = firstInserted; k < nodes.size(); ++k)
  {
    result.UV.push_back(nodes[k].UV);
    result.Detail.push_back(nodes[k].Detail);
    if (!normalCoefficients.empty())
    {
      result.NormalCoefficients.push_back(nodes[k].NormalCoefficients);
    }
    result.InputIds.push_back(-1);
    for (const auto& t : nodes[k].From)
    {
      result.TermPoints.push_back(t.first);
      result.TermWeights.push_back(t.second);
    }
    result.TermOffsets.push_back(result.TermPoints.size());
  }
  if (progress)
  {
    progress(1.0);
  }
  return result;
}

} // namespace pointdetail
