#include "DetailResampling.h"

#include "DelaunayTriangulation2.h"
#include "DetailExtraction.h"
#include "Error.h"
#include "KdTree.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <utility>

namespace pointdetail
{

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

void Check(const BSplineLattice& original, const BSplineLattice& deformed, const Points2& uv, const Points3& detail,
  const Points3& normalCoefficients)
{
  if (!original.IsValid() || !deformed.IsValid())
  {
    throw Error("a base surface lattice is invalid (empty domain or non-finite control points)");
  }
  if (!original.SameShape(deformed))
  {
    throw Error("the original and the deformed lattice differ in shape: resampling compares one edit of one lattice");
  }
  if (detail.size() != uv.size() || (!normalCoefficients.empty() && normalCoefficients.size() != uv.size()))
  {
    throw Error("the points have " + std::to_string(uv.size()) + " parameters but " + std::to_string(detail.size()) +
      " details");
  }
}

// the input points carried by a control point that differs between the lattices
std::vector<char> DeformedRegion(const BSplineLattice& original, const BSplineLattice& deformed, const Points2& uv)
{
  std::vector<char> moved(original.Size(), 0);
  for (std::size_t c = 0; c < original.Size(); ++c)
  {
    moved[c] = original.Points()[c] != deformed.Points()[c];
  }
  std::vector<char> region(uv.size(), 0);
  ParallelFor(0, uv.size(), [&](std::size_t begin, std::size_t end) {
    std::array<int, 16> indices;
    std::array<double, 16> weights;
    for (std::size_t i = begin; i < end; ++i)
    {
      original.Weights(uv[i].x(), uv[i].y(), indices, weights);
      for (int k = 0; k < 16; ++k)
      {
        if (weights[k] != 0.0 && moved[static_cast<std::size_t>(indices[k])])
        {
          region[i] = 1;
          break;
        }
      }
    }
  });
  return region;
}

double LargestTarget(const std::vector<Node>& nodes)
{
  double largest = 0.0;
  for (const auto& m : nodes)
  {
    largest = std::max(largest, m.Target);
  }
  return largest;
}

// points in cubic cells, for "is any within r" with r at most the cell size
class SpatialHash
{
public:
  explicit SpatialHash(double cell)
    : Cell(cell > 0.0 ? cell : 1.0)
  {
  }

  void Add(const Vector3& p) { this->Cells[this->Key(this->CellOf(p))].push_back(p); }

  bool AnyWithin(const Vector3& p, double radius) const
  {
    const Eigen::Vector3i c = this->CellOf(p);
    for (int dz = -1; dz <= 1; ++dz)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          const auto found = this->Cells.find(this->Key(c + Eigen::Vector3i(dx, dy, dz)));
          if (found == this->Cells.end())
          {
            continue;
          }
          for (const auto& q : found->second)
          {
            if ((q - p).squaredNorm() < radius * radius)
            {
              return true;
            }
          }
        }
      }
    }
    return false;
  }

private:
  Eigen::Vector3i CellOf(const Vector3& p) const { return (p / this->Cell).array().floor().cast<int>(); }
  static std::int64_t Key(const Eigen::Vector3i& c)
  {
    return (static_cast<std::int64_t>(c.x()) * 73856093) ^ (static_cast<std::int64_t>(c.y()) * 19349663) ^
      (static_cast<std::int64_t>(c.z()) * 83492791);
  }

  double Cell;
  std::unordered_map<std::int64_t, Points3> Cells;
};

void Triangulate(const std::vector<Node>& nodes, const IndexList& which, DelaunayTriangulation2& mesh)
{
  std::vector<std::pair<DelaunayKernel::Point_2, Index>> sites;
  sites.reserve(which.size());
  for (Index k : which)
  {
    const Vector2& p = nodes[static_cast<std::size_t>(k)].UV;
    sites.emplace_back(DelaunayKernel::Point_2(p.x(), p.y()), k);
  }
  mesh.insert(sites.begin(), sites.end());
}
} // namespace

DetailResamplingResult ResampleDetail(const BSplineLattice& original, const BSplineLattice& deformed,
  const Points2& uv, const Points3& detail, const Points3& normalCoefficients,
  const DetailResamplingOptions& options, const ProgressFunction& progress)
{
  Check(original, deformed, uv, detail, normalCoefficients);
  const std::size_t n = uv.size();
  const std::vector<char> region = DeformedRegion(original, deformed, uv);
  DetailResamplingResult result;
  result.DeformedPoints = static_cast<std::size_t>(std::count(region.begin(), region.end(), 1));

  // the working set: the deformed region and a margin of two spans around it
  std::array<double, 4> box{ 1e300, -1e300, 1e300, -1e300 };
  for (std::size_t i = 0; i < n; ++i)
  {
    if (region[i])
    {
      box = { std::min(box[0], uv[i].x()), std::max(box[1], uv[i].x()), std::min(box[2], uv[i].y()),
        std::max(box[3], uv[i].y()) };
    }
  }
  const double mu = 2.0 * original.SpanWidthU(), mv = 2.0 * original.SpanWidthV();
  std::vector<Node> nodes;
  IndexList active; // input index of each of the first nodes
  for (std::size_t i = 0; i < n && result.DeformedPoints > 0; ++i)
  {
    if (uv[i].x() >= box[0] - mu && uv[i].x() <= box[1] + mu && uv[i].y() >= box[2] - mv && uv[i].y() <= box[3] + mv)
    {
      const Vector3 c = normalCoefficients.empty() ? Vector3::Zero() : normalCoefficients[i];
      nodes.push_back({ uv[i], detail[i], c, ReconstructPoint(deformed, uv[i], detail[i]), 0.0, region[i] != 0,
        { { static_cast<Index>(i), 1.0 } } });
      active.push_back(static_cast<Index>(i));
    }
  }
  if (progress)
  {
    progress(0.1);
  }

  // the original sampling: each point's longest Delaunay edge and nearest neighbour, as
  // sampled on the original surface
  Points3 before(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k)
  {
    before[k] = ReconstructPoint(original, nodes[k].UV, nodes[k].Detail);
  }
  IndexList all(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k)
  {
    all[k] = static_cast<Index>(k);
  }
  {
    DelaunayTriangulation2 mesh;
    Triangulate(nodes, all, mesh);
    for (auto e = mesh.finite_edges_begin(); e != mesh.finite_edges_end(); ++e)
    {
      const auto a = static_cast<std::size_t>(e->first->vertex(mesh.cw(e->second))->info());
      const auto b = static_cast<std::size_t>(e->first->vertex(mesh.ccw(e->second))->info());
      const double length = (before[a] - before[b]).norm();
      nodes[a].Target = std::max(nodes[a].Target, length);
      nodes[b].Target = std::max(nodes[b].Target, length);
    }
    // a point at the parameter of another (a duplicated scan vertex) is no vertex of its own:
    // it takes the length of the one it coincides with
    std::vector<double> targets;
    for (auto& m : nodes)
    {
      if (m.Target == 0.0)
      {
        const auto v = mesh.nearest_vertex(DelaunayKernel::Point_2(m.UV.x(), m.UV.y()));
        m.Target = v == nullptr ? 0.0 : nodes[static_cast<std::size_t>(v->info())].Target;
      }
      targets.push_back(m.Target);
    }
    // and no length is let fall far below the typical one, so that refinement ends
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

  // thinning, greedily in input order: a kept point drops the points piled up around it
  std::vector<char> dropped(nodes.size(), 0);
  {
    const KdTree<3> originalTree(before);
    Points3 deformedPoints(nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k)
    {
      deformedPoints[k] = nodes[k].Deformed;
    }
    const KdTree<3> deformedTree(deformedPoints);
    std::vector<KdTree<3>::Neighbor> found;
    for (std::size_t k = 0; k < nodes.size(); ++k)
    {
      if (!nodes[k].InRegion || dropped[k])
      {
        continue;
      }
      // the nearest distinct point (a scan's duplicated vertices sit at one place)
      originalTree.KNearest(before[k], 16, found);
      double spacing = 0.0;
      for (const auto& f : found)
      {
        if (f.SquaredDistance > 0.0)
        {
          spacing = std::sqrt(f.SquaredDistance);
          break;
        }
      }
      deformedTree.Radius(deformedPoints[k], options.ThinningRatio * spacing, found);
      for (const auto& f : found)
      {
        const auto m = static_cast<std::size_t>(f.Index);
        // only what the edit pushed together: duplicates of the input stay
        const bool pushedTogether =
          std::sqrt(f.SquaredDistance) < options.ThinningRatio * (before[m] - before[k]).norm();
        if (m != k && nodes[m].InRegion && !dropped[m] && pushedTogether)
        {
          dropped[m] = 1;
          ++result.Thinned;
        }
      }
    }
  }
  if (progress)
  {
    progress(0.3);
  }

  // insertion: split the edges the deformation stretched beyond the original sampling
  IndexList kept;
  for (std::size_t k = 0; k < nodes.size(); ++k)
  {
    if (!dropped[k])
    {
      kept.push_back(static_cast<Index>(k));
    }
  }
  DelaunayTriangulation2 mesh;
  Triangulate(nodes, kept, mesh);
  const std::size_t firstInserted = nodes.size();
  const auto limit = static_cast<std::size_t>(options.MaximumGrowth * static_cast<double>(result.DeformedPoints));
  for (int pass = 0; pass < options.MaximumPasses; ++pass)
  {
    // the stretched edges, as candidate midpoints
    std::vector<std::pair<std::size_t, std::size_t>> stretched;
    for (auto e = mesh.finite_edges_begin(); e != mesh.finite_edges_end(); ++e)
    {
      const auto a = static_cast<std::size_t>(e->first->vertex(mesh.cw(e->second))->info());
      const auto b = static_cast<std::size_t>(e->first->vertex(mesh.ccw(e->second))->info());
      if ((nodes[a].InRegion || nodes[b].InRegion) &&
        (nodes[a].Deformed - nodes[b].Deformed).norm() >
          options.InsertionRatio * std::max(nodes[a].Target, nodes[b].Target))
      {
        stretched.emplace_back(a, b);
      }
    }
    // Where the surface is stretched one way and compressed the other, the points beside an
    // edge already fill it, and two midpoints of one triangle may fall close together: a
    // midpoint is inserted only if no sample, old or new, lies closer than the thinning
    // distance.
    Points3 current(nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k)
    {
      current[k] = nodes[k].Deformed;
    }
    const KdTree<3> tree(current);
    SpatialHash accepted(result.DeformedPoints > 0 ? options.ThinningRatio * LargestTarget(nodes) : 1.0);
    std::vector<Node> added;
    for (const auto& [a, b] : stretched)
    {
      Node m;
      m.UV = 0.5 * (nodes[a].UV + nodes[b].UV);
      m.Detail = 0.5 * (nodes[a].Detail + nodes[b].Detail);
      m.NormalCoefficients = 0.5 * (nodes[a].NormalCoefficients + nodes[b].NormalCoefficients);
      m.Deformed = ReconstructPoint(deformed, m.UV, m.Detail);
      m.Target = 0.5 * (nodes[a].Target + nodes[b].Target);
      m.InRegion = true;
      const double clearance = options.ThinningRatio * m.Target;
      if (tree.Nearest(m.Deformed).SquaredDistance < clearance * clearance ||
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
    if (nodes.size() - firstInserted + added.size() > limit)
    {
      throw Error("resampling would insert more than " + std::to_string(limit) +
        " points: the edit stretches the surface far beyond its sampling (raise MaximumGrowth if meant)");
    }
    for (auto& m : added)
    {
      const auto vertex = mesh.insert(DelaunayKernel::Point_2(m.UV.x(), m.UV.y()));
      vertex->info() = static_cast<Index>(nodes.size());
      nodes.push_back(std::move(m));
    }
    if (progress)
    {
      progress(0.3 + 0.7 * (pass + 1) / options.MaximumPasses);
    }
  }
  result.Inserted = nodes.size() - firstInserted;

  // the output: the kept input points in their order, then the inserted ones
  std::vector<char> removed(n, 0);
  for (std::size_t k = 0; k < firstInserted; ++k)
  {
    removed[static_cast<std::size_t>(active[k])] = dropped[k];
  }
  auto add = [&](const Vector2& p, const Vector3& d, const Vector3& c, Index input, const Terms& from) {
    result.UV.push_back(p);
    result.Detail.push_back(d);
    if (!normalCoefficients.empty())
    {
      result.NormalCoefficients.push_back(c);
    }
    result.InputIds.push_back(input);
    for (const auto& t : from)
    {
      result.TermPoints.push_back(t.first);
      result.TermWeights.push_back(t.second);
    }
    result.TermOffsets.push_back(result.TermPoints.size());
  };
  result.TermOffsets.push_back(0);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!removed[i])
    {
      add(uv[i], detail[i], normalCoefficients.empty() ? Vector3::Zero() : normalCoefficients[i],
        static_cast<Index>(i), { { static_cast<Index>(i), 1.0 } });
    }
  }
  for (std::size_t k = firstInserted; k < nodes.size(); ++k)
  {
    add(nodes[k].UV, nodes[k].Detail, nodes[k].NormalCoefficients, -1, nodes[k].From);
  }
  if (progress)
  {
    progress(1.0);
  }
  return result;
}

} // namespace pointdetail
