#include "GeodesicPatchSelection.h"

#include "Error.h"
#include "KdTree.h"
#include "Parallel.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <queue>
#include <sstream>
#include <string>
#include <utility>

namespace pointdetail
{

namespace
{

// Indices into the points near the patch; 32 bits halve the memory of the neighbour lists.
using LocalIndex = std::int32_t;

constexpr double Pi = 3.14159265358979323846;
constexpr double Infinity = std::numeric_limits<double>::infinity();
constexpr std::size_t MinimumPoints = 10;
// Longest step of the boundary loop, in local point spacings (a notch's mouth, at most).
constexpr double MaximumStepInSpacings = 16.0;
// Largest angular sector around the polar centre the rim may leave without a point.
constexpr double MaximumRimGap = 0.5 * Pi;
// Share of the patch's graph edges whose normals may disagree after orienting them along the
// shortest-path tree before the slower, more careful orientation runs.
constexpr double TolerableDisagreement = 0.005;

template <typename... Parts>
std::string Message(const Parts&... parts)
{
  std::ostringstream stream;
  (stream << ... << parts);
  return stream.str();
}

// The points near the patch (copied, with their own k-d tree) and the k nearest neighbours of
// the active ones, those that may belong to the patch. Only this neighbourhood is ever looked
// at, so a small patch of a huge cloud costs little more than one pass over the cloud.
// Coincident input points (e.g. a mesh split along texture seams) are merged into one local
// point: otherwise they would fill each other's neighbour lists and cut the graph apart.
struct Neighbourhood
{
  IndexList Ids; // local -> input index (the first of coincident points); active ones first
  Points3 Points;
  std::size_t ActiveCount = 0;
  int K = 0;
  std::vector<LocalIndex> Nearest; // K per active point, nearest first, -1 when fewer exist
  std::vector<double> Spacing;     // mean distance to the K nearest, per active point
  std::vector<double> Reach;       // distance to the K-th nearest, per active point
  KdTree3 Tree;                    // over Points
  // with coincident points: the input indices merged into local point i are
  // Members[MemberOffsets[i] .. MemberOffsets[i + 1]); both empty otherwise
  std::vector<std::int64_t> MemberOffsets;
  IndexList Members;

  LocalIndex Neighbor(std::size_t i, int j) const
  {
    return this->Nearest[i * static_cast<std::size_t>(this->K) + static_cast<std::size_t>(j)];
  }

  // the neighbour lists of the active points, their spacing and reach; false when a list may
  // reach beyond the region (its K-th neighbour farther than the point's clearance)
  template <typename Clearance>
  bool FindNeighbours(Clearance clearance, bool wholeCloud, bool& coincident)
  {
    const std::size_t active = this->ActiveCount;
    const std::size_t kk = static_cast<std::size_t>(this->K);
    this->Nearest.assign(active * kk, -1);
    this->Spacing.assign(active, 0.0);
    this->Reach.assign(active, 0.0);
    std::vector<char> exact(active, 1);
    std::atomic<bool> zero{ false };
    ParallelFor(0, active, [&](std::size_t begin, std::size_t end) {
      std::vector<KdTree3::Neighbor> found;
      bool localZero = false;
      for (std::size_t i = begin; i < end; ++i)
      {
        this->Tree.KNearest(this->Points[i], kk + 1, found);
        std::size_t written = 0;
        double sum = 0.0;
        double reach = 0.0;
        for (const auto& nb : found)
        {
          // by index, not by distance: coincident points are neighbours of each other
          if (nb.Index != static_cast<Index>(i) && written < kk)
          {
            this->Nearest[i * kk + written++] = static_cast<LocalIndex>(nb.Index);
            const double d = std::sqrt(nb.SquaredDistance);
            localZero |= d == 0.0;
            sum += d;
            reach = std::max(reach, d);
          }
        }
        this->Spacing[i] = written > 0 ? sum / static_cast<double>(written) : 0.0;
        this->Reach[i] = reach;
        exact[i] = wholeCloud || reach <= clearance(this->Points[i]);
      }
      if (localZero)
      {
        zero = true;
      }
    });
    coincident = zero;
    return std::all_of(exact.begin(), exact.end(), [](char e) { return e != 0; });
  }

  // keeps one local point per position (the lowest local index, so an active one when any is)
  void MergeCoincident()
  {
    const std::size_t count = this->Points.size();
    std::vector<LocalIndex> first(count, 0);
    ParallelFor(0, count, [&](std::size_t begin, std::size_t end) {
      std::vector<KdTree3::Neighbor> found;
      for (std::size_t i = begin; i < end; ++i)
      {
        this->Tree.Radius(this->Points[i], 0.0, found);
        Index lowest = static_cast<Index>(i);
        for (const auto& nb : found)
        {
          lowest = std::min(lowest, nb.Index);
        }
        first[i] = static_cast<LocalIndex>(lowest);
      }
    });
    std::vector<LocalIndex> merged(count, -1);
    IndexList ids;
    Points3 kept;
    std::size_t active = 0;
    for (std::size_t i = 0; i < count; ++i)
    {
      if (first[i] == static_cast<LocalIndex>(i))
      {
        merged[i] = static_cast<LocalIndex>(ids.size());
        ids.push_back(this->Ids[i]);
        kept.push_back(this->Points[i]);
        active += i < this->ActiveCount;
      }
    }
    std::vector<std::int64_t> offsets(ids.size() + 1, 0);
    for (std::size_t i = 0; i < count; ++i)
    {
      offsets[static_cast<std::size_t>(merged[static_cast<std::size_t>(first[i])]) + 1]++;
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    IndexList members(count);
    std::vector<std::int64_t> cursor(offsets.begin(), offsets.end() - 1);
    for (std::size_t i = 0; i < count; ++i) // in local order: input order within each kind
    {
      const std::size_t m = static_cast<std::size_t>(merged[static_cast<std::size_t>(first[i])]);
      members[static_cast<std::size_t>(cursor[m]++)] = this->Ids[i];
    }
    this->Ids = std::move(ids);
    this->Points = std::move(kept);
    this->ActiveCount = active;
    this->MemberOffsets = std::move(offsets);
    this->Members = std::move(members);
    this->Tree.Build(this->Points);
  }
};

// Gathers the points with inRegion(p), active ones (isActive(i), a subset) first, merges
// coincident ones and finds the neighbours of the active points among them. The lists are
// exact when every active point's K-th neighbour is within clearance(p) (its distance to the
// region's border); returns false otherwise, so that the caller grows the region.
template <typename Active, typename Inside, typename Clearance>
bool GatherNeighbourhood(const Points3& points, int k, Active isActive, Inside inRegion,
  Clearance clearance, Neighbourhood& result)
{
  const std::size_t n = points.size();
  std::vector<char> kind(n, 0); // 0 outside, 1 region, 2 active
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      kind[i] = isActive(i) ? 2 : (inRegion(points[i]) ? 1 : 0);
    }
  });
  result = Neighbourhood();
  result.K = k;
  for (const int wanted : { 2, 1 })
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      if (kind[i] == wanted)
      {
        result.Ids.push_back(static_cast<Index>(i));
      }
    }
    if (wanted == 2)
    {
      result.ActiveCount = result.Ids.size();
    }
  }
  const bool wholeCloud = result.Ids.size() == n;
  result.Points.resize(result.Ids.size());
  for (std::size_t i = 0; i < result.Ids.size(); ++i)
  {
    result.Points[i] = points[static_cast<std::size_t>(result.Ids[i])];
  }
  result.Tree.Build(result.Points);
  bool coincident = false;
  const bool exact = result.FindNeighbours(clearance, wholeCloud, coincident);
  if (!coincident)
  {
    return exact;
  }
  result.MergeCoincident();
  return result.FindNeighbours(clearance, wholeCloud, coincident);
}

// The symmetric neighbour graph of the active points, in compressed rows.
struct Graph
{
  std::vector<std::int64_t> Offsets;
  std::vector<LocalIndex> Targets;

  std::size_t Size() const { return this->Offsets.size() - 1; }
};

Graph BuildGraph(const Neighbourhood& hood)
{
  const std::size_t active = hood.ActiveCount;
  const std::size_t kk = static_cast<std::size_t>(hood.K);
  const LocalIndex activeLimit = static_cast<LocalIndex>(active);
  auto isActive = [&](LocalIndex t) { return t >= 0 && t < activeLimit; };
  // j lists i: i gets j as a reverse neighbour, unless i lists j itself (no duplicates, so
  // the rows need no sorting)
  auto reverseOnly = [&](std::size_t i, LocalIndex j) {
    const LocalIndex* list = hood.Nearest.data() + static_cast<std::size_t>(j) * kk;
    return std::find(list, list + kk, static_cast<LocalIndex>(i)) == list + kk;
  };
  // row i: its own active neighbours, then those that list i but are not listed by it;
  // counted and placed with atomics, so that every pass runs in parallel
  std::vector<std::int64_t> own(active, 0);
  std::unique_ptr<std::atomic<std::int64_t>[]> reverse(new std::atomic<std::int64_t>[active]);
  ParallelFor(0, active, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      reverse[i].store(0, std::memory_order_relaxed);
    }
  });
  ParallelFor(0, active, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      for (std::size_t j = 0; j < kk; ++j)
      {
        const LocalIndex t = hood.Nearest[i * kk + j];
        if (isActive(t))
        {
          own[i]++;
          if (reverseOnly(static_cast<std::size_t>(t), static_cast<LocalIndex>(i)))
          {
            reverse[static_cast<std::size_t>(t)].fetch_add(1, std::memory_order_relaxed);
          }
        }
      }
    }
  });
  Graph graph;
  graph.Offsets.assign(active + 1, 0);
  for (std::size_t i = 0; i < active; ++i)
  {
    graph.Offsets[i + 1] = graph.Offsets[i] + own[i] + reverse[i].load(std::memory_order_relaxed);
  }
  graph.Targets.resize(static_cast<std::size_t>(graph.Offsets.back()));
  ParallelFor(0, active, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      reverse[i].store(graph.Offsets[i] + own[i], std::memory_order_relaxed); // next free slot
    }
  });
  ParallelFor(0, active, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      std::int64_t slot = graph.Offsets[i];
      for (std::size_t j = 0; j < kk; ++j)
      {
        const LocalIndex t = hood.Nearest[i * kk + j];
        if (isActive(t))
        {
          graph.Targets[static_cast<std::size_t>(slot++)] = t;
          if (reverseOnly(static_cast<std::size_t>(t), static_cast<LocalIndex>(i)))
          {
            const std::int64_t at =
              reverse[static_cast<std::size_t>(t)].fetch_add(1, std::memory_order_relaxed);
            graph.Targets[static_cast<std::size_t>(at)] = static_cast<LocalIndex>(i);
          }
        }
      }
    }
  });
  return graph;
}

struct ShortestPaths
{
  std::vector<double> Distance;   // Infinity where not reached
  std::vector<LocalIndex> Parent; // -1 at the sources and where not reached
  std::vector<LocalIndex> Order;  // the reached vertices, parents before children
};

// Dijkstra from `sources` over the vertices with allowed[v] (all when empty), up to distance
// `limit`. With the any-angle shortcut of Theta*, a vertex may take its predecessor's parent
// as its own parent when the straight segment is at most twice the predecessor's neighbour
// reach: this removes most of the metrication error of a k-nearest graph (8% on a regular grid
// with k = 10) while every segment stays a few spacings long, short enough to follow the
// surface.
ShortestPaths ComputeShortestPaths(const Graph& graph, const Neighbourhood& hood,
  const std::vector<LocalIndex>& sources, double limit, const std::vector<char>& allowed)
{
  const std::size_t count = graph.Size();
  ShortestPaths paths;
  paths.Distance.assign(count, Infinity);
  paths.Parent.assign(count, -1);
  paths.Order.reserve(count);
  std::vector<char> settled(count, 0);
  using Item = std::pair<double, LocalIndex>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (const LocalIndex s : sources)
  {
    paths.Distance[static_cast<std::size_t>(s)] = 0.0;
    queue.push({ 0.0, s });
  }
  const Points3& p = hood.Points;
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    const std::size_t vi = static_cast<std::size_t>(v);
    if (settled[vi] || d > paths.Distance[vi])
    {
      continue;
    }
    if (d > limit)
    {
      break;
    }
    settled[vi] = 1;
    paths.Order.push_back(v);
    const LocalIndex up = paths.Parent[vi];
    const double shortcut = 2.0 * hood.Reach[vi];
    for (std::int64_t e = graph.Offsets[vi]; e < graph.Offsets[vi + 1]; ++e)
    {
      const LocalIndex w = graph.Targets[static_cast<std::size_t>(e)];
      const std::size_t wi = static_cast<std::size_t>(w);
      if (settled[wi] || (!allowed.empty() && !allowed[wi]))
      {
        continue;
      }
      double candidate = d + (p[wi] - p[vi]).norm();
      LocalIndex parent = v;
      if (up >= 0)
      {
        const double straight = (p[wi] - p[static_cast<std::size_t>(up)]).norm();
        const double viaUp = paths.Distance[static_cast<std::size_t>(up)] + straight;
        if (straight <= shortcut && viaUp < candidate)
        {
          candidate = viaUp;
          parent = up;
        }
      }
      if (candidate < paths.Distance[wi])
      {
        paths.Distance[wi] = candidate;
        paths.Parent[wi] = parent;
        queue.push({ candidate, w });
      }
    }
  }
  // vertices reached but never settled (beyond the limit) do not belong to the tree
  for (std::size_t v = 0; v < count; ++v)
  {
    if (!settled[v])
    {
      paths.Distance[v] = Infinity;
      paths.Parent[v] = -1;
    }
  }
  return paths;
}

// An orthonormal frame of the plane normal to n (n unit).
Vector3 AnyPerpendicular(const Vector3& n)
{
  const Vector3 axis = std::abs(n.x()) < 0.6 ? Vector3::UnitX() : Vector3::UnitY();
  return (axis - axis.dot(n) * n).normalized();
}

// The frame vector e (normal to a) turned by the smallest rotation that takes the unit normal
// a onto b (Rodrigues' formula), then made exactly normal to b.
Vector3 TurnOnto(const Vector3& e, const Vector3& a, const Vector3& b)
{
  const double c = a.dot(b);
  Vector3 turned = e;
  if (c > -1.0 + 1e-12)
  {
    const Vector3 k = a.cross(b);
    turned = c * e + k.cross(e) + k * (k.dot(e) / (1.0 + c));
  }
  turned -= turned.dot(b) * b;
  const double length = turned.norm();
  return length > 1e-12 ? Vector3(turned / length) : AnyPerpendicular(b);
}

// Normal by principal component analysis of the point and its neighbours; zero when they span
// no plane.
Vector3 EstimateNormal(const Neighbourhood& hood, std::size_t i)
{
  Vector3 mean = hood.Points[i];
  int count = 1;
  for (int j = 0; j < hood.K; ++j)
  {
    const LocalIndex t = hood.Neighbor(i, j);
    if (t >= 0)
    {
      mean += hood.Points[static_cast<std::size_t>(t)];
      ++count;
    }
  }
  mean /= count;
  Eigen::Matrix3d covariance = (hood.Points[i] - mean) * (hood.Points[i] - mean).transpose();
  for (int j = 0; j < hood.K; ++j)
  {
    const LocalIndex t = hood.Neighbor(i, j);
    if (t >= 0)
    {
      const Vector3 d = hood.Points[static_cast<std::size_t>(t)] - mean;
      covariance += d * d.transpose();
    }
  }
  if (count < 3 || !(covariance.trace() > 0))
  {
    return Vector3::Zero();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  return solver.eigenvectors().col(0).normalized();
}

// A monotone stand-in for the polar angle of (x, y), in [0, 4): sorting by it sorts by angle
// without the cost of atan2.
double PseudoAngle(double x, double y)
{
  const double t = y / (std::abs(x) + std::abs(y));
  return x >= 0 ? (t < 0 ? 4.0 + t : t) : 2.0 - t;
}

// True when the given neighbours, seen in the tangent plane of point i, leave an empty sector
// wider than a right angle.
template <typename Neighbours>
bool LeavesRightAngleGap(const Neighbourhood& hood, std::size_t i, const Vector3& t1,
  const Vector3& t2, Neighbours forEachNeighbour,
  std::vector<std::pair<double, Vector2>>& directions)
{
  directions.clear();
  forEachNeighbour([&](LocalIndex t) {
    const Vector3 d = hood.Points[static_cast<std::size_t>(t)] - hood.Points[i];
    const Vector2 flat(d.dot(t1), d.dot(t2));
    if (flat.x() != 0.0 || flat.y() != 0.0)
    {
      directions.emplace_back(PseudoAngle(flat.x(), flat.y()), flat);
    }
  });
  if (directions.size() < 3)
  {
    return true;
  }
  std::sort(directions.begin(), directions.end(),
    [](const auto& a, const auto& b) { return a.first < b.first; });
  // the counter-clockwise turn from one direction to the next exceeds 90 degrees exactly when
  // their dot product or their cross product is negative
  for (std::size_t a = 0; a < directions.size(); ++a)
  {
    const Vector2& u = directions[a].second;
    const Vector2& v = directions[(a + 1) % directions.size()].second;
    if (u.dot(v) < 0 || u.x() * v.y() - u.y() * v.x() < 0)
    {
      return true;
    }
  }
  return false;
}

// True when the point sits on an edge of the sampled surface: its neighbours (its k nearest
// and those that have it among theirs), seen in its tangent plane, leave an empty sector
// wider than a right angle. On irregular samplings a few interior points in a thousand show
// such a sector among their neighbours, none among their neighbours' neighbours; an edge
// point shows it in both.
bool HasAngularGap(const Neighbourhood& hood, const Graph& graph, std::size_t i,
  const Vector3& normal, std::vector<std::pair<double, Vector2>>& directions)
{
  const std::size_t active = hood.ActiveCount;
  // the graph's row holds the active ones of the k nearest; the others are added from the list
  auto ring = [&](std::size_t v, auto&& visit) {
    for (std::int64_t e = graph.Offsets[v]; e < graph.Offsets[v + 1]; ++e)
    {
      visit(graph.Targets[static_cast<std::size_t>(e)]);
    }
    for (int j = 0; j < hood.K; ++j)
    {
      const LocalIndex t = hood.Neighbor(v, j);
      if (t >= 0 && static_cast<std::size_t>(t) >= active)
      {
        visit(t);
      }
    }
  };
  const Vector3 t1 = AnyPerpendicular(normal);
  const Vector3 t2 = normal.cross(t1);
  if (!LeavesRightAngleGap(
        hood, i, t1, t2, [&](auto&& visit) { ring(i, visit); }, directions))
  {
    return false;
  }
  auto twoRings = [&](auto&& visit) {
    ring(i, [&](LocalIndex t) {
      visit(t);
      if (static_cast<std::size_t>(t) < active) // only active points have their lists
      {
        ring(static_cast<std::size_t>(t), [&](LocalIndex u) {
          if (static_cast<std::size_t>(u) != i)
          {
            visit(u);
          }
        });
      }
    });
  };
  return LeavesRightAngleGap(hood, i, t1, t2, twoRings, directions);
}

double Cross(const Vector2& a, const Vector2& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0.0;
  }
  auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// Refines the boundary between two consecutive loop points a and b (in angle order) with the
// rim candidates strictly between them in angle, like quickhull in polar coordinates: the one
// farthest outside the chord a-b in the tangent plane goes in first, so that no rim point is
// left outside the loop; when none is outside and the step is longer than 1.5 spacings, the one
// nearest the step's middle within a spacing of the chord splits it (so that the loop follows
// a rim that runs nearly radially, and does not dive inwards to a hole's rim).
struct LoopRefinement
{
  const Neighbourhood& Hood;
  const Points2& Tangent;
  const std::vector<char>& InPatch;
  std::vector<std::pair<double, LocalIndex>> ByAngle; // rim candidates, ascending angle

  // depth bounds the recursion on pathological rims (what is left outside is dropped later)
  void Split(LocalIndex a, LocalIndex b, std::vector<LocalIndex>& out, int depth = 0) const
  {
    if (depth > 64)
    {
      return;
    }
    const std::size_t ai = static_cast<std::size_t>(a);
    const std::size_t bi = static_cast<std::size_t>(b);
    const double local = 0.5 * (this->Hood.Spacing[ai] + this->Hood.Spacing[bi]);
    const bool longStep = (this->Hood.Points[ai] - this->Hood.Points[bi]).norm() > 1.5 * local;
    const Vector2& ua = this->Tangent[ai];
    const Vector2& ub = this->Tangent[bi];
    const double angleA = std::atan2(ua.y(), ua.x());
    const double sector = Wrap(std::atan2(ub.y(), ub.x()) - angleA);
    const Vector2 chord = ub - ua;
    const double chordLength = chord.norm();
    if (!(sector > 0) || !(chordLength > 0))
    {
      return;
    }
    const std::size_t count = this->ByAngle.size();
    std::size_t index =
      static_cast<std::size_t>(std::upper_bound(this->ByAngle.begin(), this->ByAngle.end(),
                                 std::make_pair(angleA, std::numeric_limits<LocalIndex>::max())) -
        this->ByAngle.begin());
    LocalIndex outermost = -1;
    double outermostDistance = 1e-12 * chordLength;
    LocalIndex middle = -1;
    double middleOffset = Infinity;
    for (std::size_t visited = 0; visited < count; ++visited, ++index)
    {
      const auto& [angle, c] = this->ByAngle[index % count];
      const double offset = Wrap(angle - angleA);
      if (offset >= sector)
      {
        break;
      }
      if (!(offset > 0) || c == a || c == b || !this->InPatch[static_cast<std::size_t>(c)])
      {
        continue;
      }
      const Vector2 d = this->Tangent[static_cast<std::size_t>(c)] - ua;
      // the centre is on the left of a -> b: outside is on the right
      const double outside = -Cross(chord, d) / chordLength;
      if (outside > outermostDistance)
      {
        outermostDistance = outside;
        outermost = c;
      }
      const double t = d.dot(chord) / (chordLength * chordLength);
      if (longStep && t > 0 && t < 1 && std::abs(outside) <= local &&
        std::abs(t - 0.5) < middleOffset)
      {
        middleOffset = std::abs(t - 0.5);
        middle = c;
      }
    }
    const LocalIndex best = outermost >= 0 ? outermost : middle;
    if (best < 0)
    {
      return;
    }
    this->Split(a, best, out, depth + 1);
    out.push_back(best);
    this->Split(best, b, out, depth + 1);
  }

  // an angle difference in [0, 2 pi)
  static double Wrap(double angle)
  {
    const double wrapped = std::fmod(angle, 2.0 * Pi);
    return wrapped < 0 ? wrapped + 2.0 * Pi : wrapped;
  }
};

void CheckInput(const Points3& points, const Points3& normals, const PatchSelectionOptions& options)
{
  const std::size_t n = points.size();
  if (n < MinimumPoints)
  {
    throw Error(
      Message("patch selection needs at least ", MinimumPoints, " points, the input has ", n));
  }
  if (!normals.empty() && normals.size() != n)
  {
    throw Error(Message("the input has ", normals.size(), " normals for ", n, " points"));
  }
  if (options.NumberOfNeighbors < 3)
  {
    throw Error(
      Message("the number of neighbours must be at least 3, not ", options.NumberOfNeighbors));
  }
  std::vector<char> bad(n, 0);
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      bad[i] = !points[i].allFinite() || (!normals.empty() && !normals[i].allFinite());
    }
  });
  const auto first = std::find(bad.begin(), bad.end(), 1);
  if (first != bad.end())
  {
    const std::size_t i = static_cast<std::size_t>(first - bad.begin());
    throw Error(Message(points[i].allFinite() ? "the normal of point " : "point ", i,
      " has a NaN or infinite coordinate"));
  }
  if (!options.Marked.empty())
  {
    if (options.Marked.size() != n)
    {
      throw Error(
        Message("the selection marks ", options.Marked.size(), " values for ", n, " points"));
    }
    return;
  }
  if (!std::isfinite(options.Radius) || !(options.Radius > 0.0))
  {
    throw Error(Message("the radius must be positive and finite, not ", options.Radius));
  }
  if (options.SeedId >= static_cast<Index>(n))
  {
    throw Error(
      Message("the seed id ", options.SeedId, " is not a point of the input (", n, " points)"));
  }
  if (options.SeedId < 0 && !options.SeedPoint.allFinite())
  {
    throw Error("the seed point has a NaN or infinite coordinate");
  }
}

Index NearestPoint(const Points3& points, const Vector3& q)
{
  std::pair<double, Index> best{ Infinity, -1 };
  std::mutex mutex;
  ParallelFor(0, points.size(), [&](std::size_t begin, std::size_t end) {
    std::pair<double, Index> local{ Infinity, -1 };
    for (std::size_t i = begin; i < end; ++i)
    {
      const double d2 = (points[i] - q).squaredNorm();
      if (d2 < local.first)
      {
        local = { d2, static_cast<Index>(i) };
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    best = std::min(best, local); // ties go to the lower index, whatever the chunking
  });
  return best.second;
}

// The centroid of the points and their root-mean-square distance from it.
std::pair<Vector3, double> CentroidAndSpread(const Points3& points)
{
  Vector3 sum = Vector3::Zero();
  double squares = 0.0;
  std::mutex mutex;
  ParallelFor(0, points.size(), [&](std::size_t begin, std::size_t end) {
    Vector3 local = Vector3::Zero();
    double localSquares = 0.0;
    for (std::size_t i = begin; i < end; ++i)
    {
      local += points[i];
      localSquares += points[i].squaredNorm();
    }
    std::lock_guard<std::mutex> lock(mutex);
    sum += local;
    squares += localSquares;
  });
  const double count = static_cast<double>(points.size());
  const Vector3 centroid = sum / count;
  return { centroid, std::sqrt(std::max(0.0, squares / count - centroid.squaredNorm())) };
}

// Rejects patches whose points coincide or lie on one line: they have no tangent plane.
// inputCount, when not 0, is the number of input points the patch stands for.
void CheckSpansAPlane(
  const Neighbourhood& hood, const std::vector<char>& inPatch, std::size_t inputCount)
{
  Vector3 mean = Vector3::Zero();
  double count = 0.0;
  for (std::size_t i = 0; i < hood.ActiveCount; ++i)
  {
    if (inPatch[i])
    {
      mean += hood.Points[i];
      count += 1.0;
    }
  }
  mean /= count;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < hood.ActiveCount; ++i)
  {
    if (inPatch[i])
    {
      const Vector3 d = hood.Points[i] - mean;
      covariance += d * d.transpose();
    }
  }
  covariance /= count;
  if (inputCount > 0)
  {
    count = static_cast<double>(inputCount); // what the user sees: input points, not positions
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance, Eigen::EigenvaluesOnly);
  const Vector3 lambda = solver.eigenvalues().cwiseMax(0.0); // ascending
  const double scale = 1e-12 * std::max(1.0, mean.norm());
  if (std::sqrt(lambda[2]) <= scale)
  {
    throw Error(Message("the ", count, " points of the patch all coincide: they span no surface"));
  }
  if (lambda[1] <= 1e-10 * lambda[2])
  {
    throw Error(Message("the ", count, " points of the patch are collinear: they span no surface"));
  }
}

// Orients the normals of the patch like their parents' along the shortest-path tree from the
// centre (cheap, and consistent with the frames the exponential map carries down that tree).
// Where that leaves many neighbours disagreeing (sharp features, noisy or anisotropic
// sampling), they are oriented again along a maximum-agreement spanning tree (Hoppe et al.
// 1992), which takes the most reliable edges first.
void OrientNormals(const Graph& graph, const std::vector<char>& inPatch, const ShortestPaths& tree,
  LocalIndex centre, Points3& normals)
{
  for (const LocalIndex v : tree.Order)
  {
    const LocalIndex up = tree.Parent[static_cast<std::size_t>(v)];
    Vector3& nv = normals[static_cast<std::size_t>(v)];
    if (nv.squaredNorm() == 0)
    {
      nv = up >= 0 ? normals[static_cast<std::size_t>(up)] : Vector3::UnitZ();
    }
    else if (up >= 0 && nv.dot(normals[static_cast<std::size_t>(up)]) < 0)
    {
      nv = -nv;
    }
  }
  const std::size_t count = graph.Size();
  std::atomic<std::int64_t> edges{ 0 };
  std::atomic<std::int64_t> disagreeing{ 0 };
  ParallelFor(0, count, [&](std::size_t begin, std::size_t end) {
    std::int64_t all = 0;
    std::int64_t bad = 0;
    for (std::size_t i = begin; i < end; ++i)
    {
      if (!inPatch[i])
      {
        continue;
      }
      for (std::int64_t e = graph.Offsets[i]; e < graph.Offsets[i + 1]; ++e)
      {
        const std::size_t j = static_cast<std::size_t>(graph.Targets[static_cast<std::size_t>(e)]);
        if (inPatch[j])
        {
          ++all;
          bad += normals[i].dot(normals[j]) < 0;
        }
      }
    }
    edges += all;
    disagreeing += bad;
  });
  if (static_cast<double>(disagreeing.load()) <=
    TolerableDisagreement * static_cast<double>(edges.load()))
  {
    return;
  }
  std::vector<char> done(count, 0);
  using Item = std::pair<double, std::pair<LocalIndex, LocalIndex>>; // cost, (vertex, parent)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  queue.push({ 0.0, { centre, -1 } });
  while (!queue.empty())
  {
    const auto [cost, edge] = queue.top();
    queue.pop();
    const auto [v, up] = edge;
    const std::size_t vi = static_cast<std::size_t>(v);
    if (done[vi])
    {
      continue;
    }
    done[vi] = 1;
    if (up >= 0 && normals[vi].dot(normals[static_cast<std::size_t>(up)]) < 0)
    {
      normals[vi] = -normals[vi];
    }
    for (std::int64_t e = graph.Offsets[vi]; e < graph.Offsets[vi + 1]; ++e)
    {
      const LocalIndex w = graph.Targets[static_cast<std::size_t>(e)];
      if (inPatch[static_cast<std::size_t>(w)] && !done[static_cast<std::size_t>(w)])
      {
        queue.push(
          { 1.0 - std::abs(normals[vi].dot(normals[static_cast<std::size_t>(w)])), { w, v } });
      }
    }
  }
}

// How the rim is put in order: polar angles around the centre in one of two planar maps.
enum class PolarMap
{
  // the projection onto the patch's mean tangent plane: robust on bumpy patches, right for
  // height fields over that plane (caps up to a hemisphere)
  Projection,
  // the discrete exponential map (Schmidt et al. 2006): follows patches more curved than a
  // hemisphere, but has a cut behind every bump that deflects the shortest paths, where rim
  // points behind the bump take the angles of its sides
  ExponentialMap
};

// Everything the boundary loop is built from.
struct LoopInput
{
  const Neighbourhood& Hood;
  const std::vector<char>& InPatch;
  const Points3& Normals;
  const std::vector<LocalIndex>& RimPoints;
  const ShortestPaths& Polar; // the shortest paths from the centre
  LocalIndex Centre;
};

struct LoopResult
{
  std::vector<LocalIndex> Loop;
  Points2 Tangent;
  std::vector<char> InPatch;
};

Points2 MapAroundCentre(const LoopInput& in, PolarMap map)
{
  const std::size_t active = in.Hood.ActiveCount;
  Points2 tangent(active, Vector2::Zero());
  if (map == PolarMap::Projection)
  {
    Vector3 meanNormal = Vector3::Zero();
    for (std::size_t i = 0; i < active; ++i)
    {
      if (in.InPatch[i])
      {
        meanNormal += in.Normals[i];
      }
    }
    if (!(meanNormal.norm() > 0))
    {
      meanNormal = in.Normals[static_cast<std::size_t>(in.Centre)];
    }
    meanNormal.normalize();
    const Vector3 e1 = AnyPerpendicular(meanNormal);
    const Vector3 e2 = meanNormal.cross(e1);
    const Vector3 origin = in.Hood.Points[static_cast<std::size_t>(in.Centre)];
    ParallelFor(0, active, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        const Vector3 d = in.Hood.Points[i] - origin;
        tangent[i] = Vector2(d.dot(e1), d.dot(e2));
      }
    });
    return tangent;
  }
  // tangent coordinates and frames carried down the tree, each step measured in the parent's
  // tangent plane and the frame turned onto the child's normal
  std::vector<Vector3> axis(active, Vector3::Zero());
  axis[static_cast<std::size_t>(in.Centre)] =
    AnyPerpendicular(in.Normals[static_cast<std::size_t>(in.Centre)]);
  for (const LocalIndex v : in.Polar.Order)
  {
    const std::size_t vi = static_cast<std::size_t>(v);
    const LocalIndex up = in.Polar.Parent[vi];
    if (up < 0)
    {
      continue;
    }
    const std::size_t ui = static_cast<std::size_t>(up);
    const Vector3& nu = in.Normals[ui];
    const Vector3 e1 = axis[ui];
    const Vector3 e2 = nu.cross(e1);
    const Vector3 step = in.Hood.Points[vi] - in.Hood.Points[ui];
    Vector3 flat = step - step.dot(nu) * nu;
    const double flatLength = flat.norm();
    if (flatLength > 0)
    {
      flat *= step.norm() / flatLength; // keep the step's length, as geodesic polar coordinates do
    }
    tangent[vi] = tangent[ui] + Vector2(flat.dot(e1), flat.dot(e2));
    axis[vi] = TurnOnto(e1, nu, in.Normals[vi]);
  }
  return tangent;
}

// Orders the rim into the boundary loop in the given map, drops the patch points outside it,
// and checks it; throws Error when the patch is not disk-like in this map.
LoopResult BuildLoop(const LoopInput& in, PolarMap map)
{
  const Neighbourhood& hood = in.Hood;
  const std::size_t active = hood.ActiveCount;
  LoopResult result;
  result.Tangent = MapAroundCentre(in, map);
  result.InPatch = in.InPatch;
  const Points2& tangent = result.Tangent;
  std::vector<char>& inPatch = result.InPatch;
  auto angleOf = [&](LocalIndex v) {
    const Vector2& u = tangent[static_cast<std::size_t>(v)];
    return std::atan2(u.y(), u.x());
  };

  // rim candidates binned by polar angle, the outermost of each bin, in angle order; bins two
  // spacings wide along the rim, so that nearly every bin holds a point of the rim (the steps
  // are split again below)
  std::vector<LocalIndex> candidates;
  std::vector<double> candidateSpacing;
  std::vector<double> candidateRadius;
  for (const LocalIndex v : in.RimPoints)
  {
    if (v != in.Centre && tangent[static_cast<std::size_t>(v)].squaredNorm() > 0)
    {
      candidates.push_back(v);
      candidateSpacing.push_back(hood.Spacing[static_cast<std::size_t>(v)]);
      candidateRadius.push_back(tangent[static_cast<std::size_t>(v)].norm());
    }
  }
  const double rimSpacing = Median(candidateSpacing);
  const double rimRadius = Median(candidateRadius);
  int bins = 8;
  if (rimSpacing > 0)
  {
    bins = static_cast<int>(std::clamp(Pi * rimRadius / rimSpacing, 8.0, 1.0e6));
  }
  std::vector<LocalIndex> outermost(static_cast<std::size_t>(bins), -1);
  for (const LocalIndex v : candidates)
  {
    const int b = std::clamp(static_cast<int>((angleOf(v) + Pi) / (2.0 * Pi) * bins), 0, bins - 1);
    LocalIndex& best = outermost[static_cast<std::size_t>(b)];
    if (best < 0 ||
      tangent[static_cast<std::size_t>(v)].squaredNorm() >
        tangent[static_cast<std::size_t>(best)].squaredNorm())
    {
      best = v;
    }
  }
  std::vector<LocalIndex> loop;
  for (const LocalIndex v : outermost)
  {
    if (v >= 0)
    {
      loop.push_back(v);
    }
  }
  {
    double widest = 2.0 * Pi;
    if (!loop.empty())
    {
      widest = angleOf(loop.front()) + 2.0 * Pi - angleOf(loop.back());
      for (std::size_t a = 1; a < loop.size(); ++a)
      {
        widest = std::max(widest, angleOf(loop[a]) - angleOf(loop[a - 1]));
      }
    }
    if (loop.size() < 3 || widest > MaximumRimGap)
    {
      throw Error(Message(
        "the patch is not disk-like: its rim does not go all the way around the seed "
        "(no rim point in a sector of ",
        std::lround(widest * 180.0 / Pi),
        " degrees); the selection may wrap around a thin part of the surface: reduce the radius or "
        "move the seed"));
    }
  }

  // where one bin held several rim points (the rim runs nearly radially, or bulges out), split
  // the steps
  {
    LoopRefinement refinement{ hood, tangent, inPatch, {} };
    for (const LocalIndex v : candidates)
    {
      refinement.ByAngle.emplace_back(angleOf(v), v);
    }
    std::sort(refinement.ByAngle.begin(), refinement.ByAngle.end());
    std::vector<LocalIndex> refined;
    for (std::size_t a = 0; a < loop.size(); ++a)
    {
      refined.push_back(loop[a]);
      refinement.Split(loop[a], loop[(a + 1) % loop.size()], refined);
    }
    // start at the smallest angle again, so that the angles ascend along the loop
    const auto first = std::min_element(refined.begin(), refined.end(),
      [&](LocalIndex a, LocalIndex b) { return angleOf(a) < angleOf(b); });
    std::rotate(refined.begin(), first, refined.end());
    loop = std::move(refined);
  }
  std::vector<double> loopAngle;
  for (const LocalIndex v : loop)
  {
    loopAngle.push_back(angleOf(v));
  }

  // drop the points outside the loop (farther from the centre than the loop at their angle),
  // so that the loop bounds the patch
  std::vector<char> onLoop(active, 0);
  for (const LocalIndex v : loop)
  {
    onLoop[static_cast<std::size_t>(v)] = 1;
  }
  ParallelFor(
    0, active,
    [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        if (!inPatch[i] || onLoop[i] || static_cast<LocalIndex>(i) == in.Centre)
        {
          continue;
        }
        const Vector2& u = tangent[i];
        const double angle = std::atan2(u.y(), u.x());
        const std::size_t next =
          static_cast<std::size_t>(
            std::upper_bound(loopAngle.begin(), loopAngle.end(), angle) - loopAngle.begin()) %
          loop.size();
        const std::size_t previous = (next + loop.size() - 1) % loop.size();
        const Vector2& a = tangent[static_cast<std::size_t>(loop[previous])];
        const Vector2& b = tangent[static_cast<std::size_t>(loop[next])];
        const Vector2 direction(std::cos(angle), std::sin(angle));
        const double denominator = Cross(direction, b - a);
        const double limit =
          std::abs(denominator) > 1e-300 ? Cross(a, b) / denominator : std::max(a.norm(), b.norm());
        if (u.norm() > limit * (1.0 + 1e-9))
        {
          inPatch[i] = 0;
        }
      }
    },
    1024);

  // A long step may bridge the mouth of a narrow notch of unselected surface (a rim that is not
  // star-shaped around the centre), but not empty space, which is a disk that wrapped around a
  // thin part and met itself or a rim across a gap in the sampling: such a step must stay near
  // the sampled surface all along. And no step may be much longer than the spacing.
  for (std::size_t a = 0; a < loop.size(); ++a)
  {
    const std::size_t i = static_cast<std::size_t>(loop[a]);
    const std::size_t j = static_cast<std::size_t>(loop[(a + 1) % loop.size()]);
    const double step = (hood.Points[i] - hood.Points[j]).norm();
    const double local = 0.5 * (hood.Spacing[i] + hood.Spacing[j]);
    if (step <= 3.0 * local)
    {
      continue;
    }
    bool nearSurface = step <= MaximumStepInSpacings * local;
    const double tolerance = std::max(2.0 * local, 0.1 * step);
    for (int sample = 1; sample < 10 && nearSurface; ++sample)
    {
      const double t = 0.1 * sample;
      const Vector3 q = (1.0 - t) * hood.Points[i] + t * hood.Points[j];
      nearSurface = std::sqrt(hood.Tree.Nearest(q).SquaredDistance) <= tolerance;
    }
    if (!nearSurface)
    {
      throw Error(Message("the patch is not disk-like: its boundary jumps by ", step,
        " between the points ", hood.Ids[i], " and ", hood.Ids[j], " (", step / local,
        " times the local point spacing); the selection may reach around a thin part of the "
        "surface or across a gap: reduce the radius or move the seed"));
    }
  }

  // counter-clockwise seen from the normals: the loop's vector area along their sum
  Vector3 centroid = Vector3::Zero();
  for (const LocalIndex v : loop)
  {
    centroid += hood.Points[static_cast<std::size_t>(v)];
  }
  centroid /= static_cast<double>(loop.size());
  Vector3 area = Vector3::Zero();
  for (std::size_t a = 0; a < loop.size(); ++a)
  {
    area += (hood.Points[static_cast<std::size_t>(loop[a])] - centroid)
              .cross(hood.Points[static_cast<std::size_t>(loop[(a + 1) % loop.size()])] - centroid);
  }
  Vector3 up = Vector3::Zero();
  for (std::size_t i = 0; i < active; ++i)
  {
    if (inPatch[i])
    {
      up += in.Normals[i];
    }
  }
  if (area.dot(up) < 0)
  {
    std::reverse(loop.begin() + 1, loop.end());
  }
  result.Loop = std::move(loop);
  return result;
}

} // namespace

PatchSelection SelectGeodesicPatch(const Points3& points, const Points3& normals,
  const PatchSelectionOptions& options, const ProgressFunction& progress)
{
  auto report = [&](double fraction) {
    if (progress)
    {
      progress(fraction);
    }
  };
  CheckInput(points, normals, options);
  const std::size_t n = points.size();
  const bool markedMode = !options.Marked.empty();
  const int k = std::min(options.NumberOfNeighbors, static_cast<int>(n) - 1);
  report(0.0);

  // 1. the neighbourhood: the geodesic disk lies inside the Euclidean ball of the radius (a
  //    graph path is never shorter than the chord), the marked patch inside its bounding box
  Neighbourhood hood;
  Index seedId = -1;
  if (markedMode)
  {
    Vector3 lo = Vector3::Constant(Infinity);
    Vector3 hi = -lo;
    std::size_t marked = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (options.Marked[i])
      {
        lo = lo.cwiseMin(points[i]);
        hi = hi.cwiseMax(points[i]);
        ++marked;
      }
    }
    if (marked == 0)
    {
      throw Error("no point is marked in the selection");
    }
    if (marked < MinimumPoints)
    {
      throw Error(
        Message("only ", marked, " points are marked; a patch needs at least ", MinimumPoints));
    }
    double margin = std::max(0.05 * (hi - lo).norm(), 1e-9 * (1.0 + lo.cwiseAbs().maxCoeff()));
    while (!GatherNeighbourhood(
      points, k, [&](std::size_t i) { return options.Marked[i] != 0; },
      [&](const Vector3& p) {
        return ((p - lo).array() >= -margin).all() && ((hi - p).array() >= -margin).all();
      },
      [&](const Vector3&) { return margin; }, hood))
    {
      margin =
        std::max(2.0 * margin, 1.5 * *std::max_element(hood.Reach.begin(), hood.Reach.end()));
    }
  }
  else
  {
    seedId = options.SeedId >= 0 ? options.SeedId : NearestPoint(points, options.SeedPoint);
    const Vector3 seed = points[static_cast<std::size_t>(seedId)];
    const double radius = options.Radius;
    double margin = 0.25 * radius;
    while (!GatherNeighbourhood(
      points, k, [&](std::size_t i) { return (points[i] - seed).norm() <= radius; },
      [&](const Vector3& p) { return (p - seed).norm() <= radius + margin; },
      [&](const Vector3& p) { return radius + margin - (p - seed).norm(); }, hood))
    {
      margin =
        std::max(2.0 * margin, 1.5 * *std::max_element(hood.Reach.begin(), hood.Reach.end()));
    }
  }
  report(0.4);
  const std::size_t active = hood.ActiveCount;
  const Graph graph = BuildGraph(hood);
  report(0.5);

  // 2. the patch
  std::vector<char> inPatch(active, 0);
  LocalIndex seed = -1;
  ShortestPaths fromSeed;
  if (markedMode)
  {
    std::fill(inPatch.begin(), inPatch.end(), 1);
    const ShortestPaths reach = ComputeShortestPaths(graph, hood, { 0 }, Infinity, {});
    if (reach.Order.size() != active)
    {
      throw Error(Message("the marked points are not one connected piece in the ", k,
        "-nearest-neighbour graph (", reach.Order.size(), " of ", active,
        " are connected to the first): mark one connected region"));
    }
  }
  else
  {
    // by position: the seed may have been merged into a coincident point
    const Vector3& seedPoint = points[static_cast<std::size_t>(seedId)];
    for (std::size_t i = 0; i < active && seed < 0; ++i)
    {
      if (hood.Points[i] == seedPoint)
      {
        seed = static_cast<LocalIndex>(i);
      }
    }
    fromSeed = ComputeShortestPaths(graph, hood, { seed }, options.Radius, {});
    for (const LocalIndex v : fromSeed.Order)
    {
      inPatch[static_cast<std::size_t>(v)] = 1;
    }
    std::size_t inputCount = 0; // merged coincident points count one by one here
    for (const LocalIndex v : fromSeed.Order)
    {
      inputCount += hood.Members.empty()
        ? 1
        : static_cast<std::size_t>(hood.MemberOffsets[static_cast<std::size_t>(v) + 1] -
            hood.MemberOffsets[static_cast<std::size_t>(v)]);
    }
    if (fromSeed.Order.size() < MinimumPoints && inputCount >= MinimumPoints)
    {
      CheckSpansAPlane(hood, inPatch, inputCount); // too few distinct positions: say why
    }
    if (fromSeed.Order.size() < MinimumPoints)
    {
      const LocalIndex nearest = hood.Neighbor(static_cast<std::size_t>(seed), 0);
      const double gap = nearest >= 0 ? (hood.Points[static_cast<std::size_t>(nearest)] -
                                          hood.Points[static_cast<std::size_t>(seed)])
                                          .norm()
                                      : Infinity;
      throw Error(Message("only ", fromSeed.Order.size(),
        " point(s) lie within the geodesic radius ", options.Radius, " of the seed (point ", seedId,
        ", whose nearest neighbour is at distance ", gap, "); a patch needs at least ",
        MinimumPoints, ": increase the radius"));
    }
  }
  CheckSpansAPlane(hood, inPatch, 0);
  report(0.55);

  // 3. normals of the patch points, right up to sign for now
  Points3 patchNormals(active, Vector3::Zero());
  ParallelFor(
    0, active,
    [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        if (!inPatch[i])
        {
          continue;
        }
        Vector3 given = Vector3::Zero();
        if (!normals.empty())
        {
          given = normals[static_cast<std::size_t>(hood.Ids[i])];
        }
        const double length = given.norm();
        patchNormals[i] = length > 0 ? Vector3(given / length) : EstimateNormal(hood, i);
      }
    },
    1024);
  report(0.65);

  // 4. rim candidates: a graph neighbour outside the patch, or an edge of the sampled surface
  std::vector<char> rim(active, 0);
  ParallelFor(
    0, active,
    [&](std::size_t begin, std::size_t end) {
      std::vector<std::pair<double, Vector2>> directions;
      for (std::size_t i = begin; i < end; ++i)
      {
        if (!inPatch[i])
        {
          continue;
        }
        bool outside = false;
        for (int j = 0; j < hood.K && !outside; ++j)
        {
          const LocalIndex t = hood.Neighbor(i, j);
          outside = t >= 0 &&
            (static_cast<std::size_t>(t) >= active || !inPatch[static_cast<std::size_t>(t)]);
        }
        for (std::int64_t e = graph.Offsets[i]; e < graph.Offsets[i + 1] && !outside; ++e)
        {
          outside = !inPatch[static_cast<std::size_t>(graph.Targets[static_cast<std::size_t>(e)])];
        }
        // a point without a normal (all its neighbours coincide) is given no say
        rim[i] = outside ||
          (patchNormals[i].squaredNorm() > 0 &&
            HasAngularGap(hood, graph, i, patchNormals[i], directions));
      }
    },
    1024);
  std::vector<LocalIndex> rimPoints;
  for (std::size_t i = 0; i < active; ++i)
  {
    if (rim[i])
    {
      rimPoints.push_back(static_cast<LocalIndex>(i));
    }
  }
  if (rimPoints.empty())
  {
    throw Error(markedMode
        ? "the patch is not disk-like: the marked points cover a whole closed surface (they have "
          "no "
          "rim); leave some points unmarked"
        : Message("the patch is not disk-like: the geodesic radius ", options.Radius,
            " covers a whole closed component of the point set (no rim); reduce the radius"));
  }
  report(0.7);

  // 5. the seed of a marked patch, and the polar centre the boundary is ordered around: the
  //    seed, unless it lies on the rim itself (e.g. on the edge of a scan)
  ShortestPaths fromRim;
  auto innermost = [&]() {
    if (fromRim.Order.empty())
    {
      fromRim = ComputeShortestPaths(graph, hood, rimPoints, Infinity, inPatch);
    }
    LocalIndex best = rimPoints.front();
    for (const LocalIndex v : fromRim.Order)
    {
      if (fromRim.Distance[static_cast<std::size_t>(v)] >
        fromRim.Distance[static_cast<std::size_t>(best)])
      {
        best = v;
      }
    }
    if (!(fromRim.Distance[static_cast<std::size_t>(best)] > 0))
    {
      throw Error("the patch is not disk-like: it is so thin that every point lies on its rim; "
                  "select a wider region");
    }
    return best;
  };
  if (markedMode)
  {
    seed = innermost();
    seedId = hood.Ids[static_cast<std::size_t>(seed)];
    fromSeed = ComputeShortestPaths(graph, hood, { seed }, Infinity, inPatch);
  }
  LocalIndex centre = seed;
  const ShortestPaths* polar = &fromSeed;
  ShortestPaths fromCentre;
  if (rim[static_cast<std::size_t>(seed)])
  {
    centre = innermost();
    fromCentre = ComputeShortestPaths(graph, hood, { centre }, Infinity, inPatch);
    polar = &fromCentre;
  }

  // 6. orient the normals consistently, then all of them like the seed's
  OrientNormals(graph, inPatch, *polar, centre, patchNormals);
  {
    const Vector3& ns = patchNormals[static_cast<std::size_t>(seed)];
    Vector3 reference =
      normals.empty() ? Vector3::Zero() : normals[static_cast<std::size_t>(seedId)];
    if (!(reference.squaredNorm() > 0))
    {
      // estimated: away from the centroid when the seed lies clearly off it along its normal
      // (outwards on a closed surface), else along the normal's largest component (up for a
      // sheet, whose heights over the centroid are small against its extent)
      const auto [centroid, spread] = CentroidAndSpread(points);
      const Vector3 away = points[static_cast<std::size_t>(seedId)] - centroid;
      if (std::abs(ns.dot(away)) > 0.25 * spread)
      {
        reference = away;
      }
      else
      {
        Index axis = 0;
        ns.cwiseAbs().maxCoeff(&axis);
        reference = Vector3::Unit(axis);
      }
    }
    if (ns.dot(reference) < 0)
    {
      for (std::size_t i = 0; i < active; ++i)
      {
        patchNormals[i] = -patchNormals[i];
      }
    }
  }
  report(0.75);

  // 7. the boundary loop, in the planar map that suits the patch first: the projection when
  //    the patch is a height field over its mean plane (all but a few noisy normals within 75
  //    degrees of their mean), else the exponential map; when the loop fails in that map, in
  //    the other
  std::array<PolarMap, 2> maps{ PolarMap::ExponentialMap, PolarMap::Projection };
  {
    Vector3 meanNormal = Vector3::Zero();
    std::size_t patchCount = 0;
    for (std::size_t i = 0; i < active; ++i)
    {
      if (inPatch[i])
      {
        meanNormal += patchNormals[i];
        ++patchCount;
      }
    }
    std::size_t steep = 0;
    if (meanNormal.norm() > 0)
    {
      meanNormal.normalize();
      for (std::size_t i = 0; i < active; ++i)
      {
        steep += inPatch[i] && patchNormals[i].dot(meanNormal) < 0.26;
      }
      if (static_cast<double>(steep) <= 0.01 * static_cast<double>(patchCount))
      {
        std::swap(maps[0], maps[1]);
      }
    }
  }
  const LoopInput loopInput{ hood, inPatch, patchNormals, rimPoints, *polar, centre };
  LoopResult boundary;
  std::string firstFailure;
  for (const PolarMap map : maps)
  {
    try
    {
      boundary = BuildLoop(loopInput, map);
      break;
    }
    catch (const Error& e)
    {
      if (firstFailure.empty())
      {
        firstFailure = e.what();
      }
    }
  }
  if (boundary.Loop.empty())
  {
    throw Error(firstFailure);
  }
  report(0.95);

  // 8. the result, in input order; merged coincident points all come back (in marked mode,
  //    those that are marked)
  PatchSelection result;
  result.SeedId = seedId;
  std::vector<std::pair<Index, LocalIndex>> members; // input index, local point
  for (std::size_t i = 0; i < active; ++i)
  {
    if (!boundary.InPatch[i])
    {
      continue;
    }
    if (hood.Members.empty())
    {
      members.emplace_back(hood.Ids[i], static_cast<LocalIndex>(i));
      continue;
    }
    for (std::int64_t m = hood.MemberOffsets[i]; m < hood.MemberOffsets[i + 1]; ++m)
    {
      const Index id = hood.Members[static_cast<std::size_t>(m)];
      if (!markedMode || options.Marked[static_cast<std::size_t>(id)])
      {
        members.emplace_back(id, static_cast<LocalIndex>(i));
      }
    }
  }
  std::sort(members.begin(), members.end());
  std::vector<Index> position(active, -1); // of each local point's first input index
  result.PatchIds.resize(members.size());
  result.Normals.resize(members.size());
  result.GeodesicDistance.resize(members.size());
  result.TangentCoordinates.resize(members.size());
  double spacing = 0.0;
  for (std::size_t m = 0; m < members.size(); ++m)
  {
    const std::size_t i = static_cast<std::size_t>(members[m].second);
    if (members[m].first == hood.Ids[i])
    {
      position[i] = static_cast<Index>(m);
    }
    result.PatchIds[m] = members[m].first;
    result.Normals[m] = patchNormals[i];
    result.GeodesicDistance[m] = fromSeed.Distance[i];
    result.TangentCoordinates[m] = boundary.Tangent[i];
    spacing += hood.Spacing[i];
  }
  result.MeanSpacing = spacing / static_cast<double>(members.size());
  result.BoundaryLoop.reserve(boundary.Loop.size());
  for (const LocalIndex v : boundary.Loop)
  {
    result.BoundaryLoop.push_back(position[static_cast<std::size_t>(v)]);
  }
  report(1.0);
  return result;
}

} // namespace pointdetail
