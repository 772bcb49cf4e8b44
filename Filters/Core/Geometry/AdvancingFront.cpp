#include "AdvancingFront.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace pointdetail
{

namespace
{
// Within this wedge round the surface's plane a candidate counts by its radius alone (radians).
const double CosBeta = std::cos(0.52);
// Past these a candidate is a sliver: it folds back over its neighbour, or one of its angles at
// the edge is so wide that the edge lies on the border of the sampling.
constexpr double CosSliverTurn = -0.86;
constexpr double CosBorderAngle = -0.86;
// The bound on a sharply turning candidate's squared radius against its neighbour's starts
// strict and rises by steps to the last, as the front needs it.
constexpr double FirstRadiusRatio = 1.1;
constexpr double RadiusRatioStep = 0.1;
constexpr double LastRadiusRatio = 5.0;

struct Candidate
{
  int Class = 0;      // 0: within the wedge, 1: turning sharper
  double Value = 0.0; // the radius (0), minus the cosine of the turn (1)
  std::array<Index, 3> Corners{};
  Index From = 0, To = 0, Apex = 0; // the boundary edge From -> To, the new corner
  double Radius = 0.0;
  std::uint32_t Stamp = 0;

  bool operator>(const Candidate& other) const
  {
    return std::tie(Class, Value, Corners, From, To) >
      std::tie(other.Class, other.Value, other.Corners, other.From, other.To);
  }
};

class AdvancingFront
{
public:
  AdvancingFront(const Points3& points, const DelaunayFacets& delaunay)
    : Points(points)
    , Delaunay(delaunay)
    , FaceCount(points.size(), 0)
    , Out(points.size())
    , In(points.size())
    , Requests(points.size())
  {
    HalfEdges.reserve(6 * points.size());
    Stamps.reserve(3 * points.size());
  }

  std::vector<std::array<Index, 3>> Run()
  {
    const std::vector<DelaunayFacet>& facets = Delaunay.Facets();
    std::vector<std::uint32_t> order(facets.size());
    std::iota(order.begin(), order.end(), std::uint32_t(0));
    std::sort(order.begin(), order.end(), [&](std::uint32_t f, std::uint32_t g) {
      return std::tie(facets[f].Radius, facets[f].Corners) <
        std::tie(facets[g].Radius, facets[g].Corners);
    });
    for (const std::uint32_t f : order)
    {
      const std::array<Index, 3>& c = facets[f].Corners;
      if (FaceCount[Slot(c[0])] == 0 && FaceCount[Slot(c[1])] == 0 && FaceCount[Slot(c[2])] == 0)
      {
        const std::size_t first = Faces.size();
        AddFace(c[0], c[1], c[2], facets[f].Radius); // a new part, wound as its corners' ranks go
        Grow();
        CloseTriangularHoles(first);
      }
    }
    return Faces;
  }

private:
  static double Squared(double x) { return x * x; }
  static std::size_t Slot(Index v) { return static_cast<std::size_t>(v); }

  std::uint64_t Key(Index from, Index to) const
  {
    return static_cast<std::uint64_t>(from) * Points.size() + static_cast<std::uint64_t>(to);
  }

  bool Has(Index from, Index to) const { return HalfEdges.count(Key(from, to)) != 0; }
  bool IsBoundary(Index from, Index to) const { return Has(from, to) && !Has(to, from); }
  bool IsInterior(Index v) const { return FaceCount[Slot(v)] > 0 && Out[Slot(v)].empty(); }

  Vector3 Normal(Index a, Index b, Index c) const
  {
    const Vector3& p = Points[Slot(a)];
    return (Points[Slot(b)] - p).cross(Points[Slot(c)] - p).normalized();
  }

  Index ThirdCorner(const std::array<Index, 3>& corners, Index a, Index b) const
  {
    for (const Index v : corners)
    {
      if (v != a && v != b)
      {
        return v;
      }
    }
    return corners[0];
  }

  // calls visit(facet index, its corner off the edge) for the facets at the edge {a, b}
  template <typename Visit>
  void ForFacetsAt(Index a, Index b, Visit visit) const
  {
    const auto [first, last] = Delaunay.At(a, b);
    for (auto at = first; at != last; ++at)
    {
      visit(at->second, ThirdCorner(Delaunay.Facets()[at->second].Corners, a, b));
    }
  }

  // The growth of one part: most plausible candidate first; when only the ones over the radius
  // bound are left, the bound rises.
  void Grow()
  {
    RadiusRatio = FirstRadiusRatio;
    for (;;)
    {
      while (!Queue.empty())
      {
        const Candidate c = Queue.top();
        Queue.pop();
        const auto stamp = Stamps.find(Key(c.From, c.To));
        if (stamp != Stamps.end() && stamp->second == c.Stamp && IsBoundary(c.From, c.To))
        {
          Try(c);
        }
      }
      if (StandBy.empty() || NeededRatio > LastRadiusRatio)
      {
        break;
      }
      RadiusRatio = std::max(RadiusRatio + RadiusRatioStep, NeededRatio);
      NeededRatio = std::numeric_limits<double>::infinity();
      std::vector<std::pair<Index, Index>> waiting;
      waiting.swap(StandBy);
      for (const auto& [from, to] : waiting)
      {
        if (IsBoundary(from, to))
        {
          Schedule(from, to);
        }
      }
    }
    StandBy.clear();
    NeededRatio = std::numeric_limits<double>::infinity();
  }

  // The face (To, From, Apex) where it keeps the surface a manifold: a new point, an ear at a
  // boundary neighbour, or a join with another stretch of its boundary cycle that an ear closes
  // at once (else the apex would be a pinch: the edge waits until the boundary there changes).
  void Try(const Candidate& c)
  {
    if (Has(c.From, c.Apex) || Has(c.Apex, c.To) || IsInterior(c.Apex))
    {
      Schedule(c.From, c.To); // the surface grew there since: another candidate
      return;
    }
    if (FaceCount[Slot(c.Apex)] == 0 || Has(c.Apex, c.From) || Has(c.To, c.Apex))
    {
      AddFace(c.To, c.From, c.Apex, c.Radius);
      return;
    }
    if (!OnOneBoundaryCycle(c.To, c.Apex, c.From))
    {
      return; // joining two cycles would make a handle, or join two parts
    }
    // the apex's stretch of boundary runs before -> apex -> after
    const Index before = In[Slot(c.Apex)].front();
    const Index after = Out[Slot(c.Apex)].front();
    const bool closeAfter = ClosesAtOnce(c, true, after);
    const bool closeBefore = ClosesAtOnce(c, false, before);
    if (!closeAfter && !closeBefore)
    {
      Requests[Slot(c.Apex)].emplace_back(c.From, c.To);
      return;
    }
    AddFace(c.To, c.From, c.Apex, c.Radius);
    if (closeAfter && IsBoundary(c.Apex, after) && IsBoundary(c.From, c.Apex) &&
      !Has(c.From, after))
    {
      AddFace(after, c.Apex, c.From, RadiusOf(after, c.Apex, c.From));
    }
    if (closeBefore && IsBoundary(before, c.Apex) && IsBoundary(c.Apex, c.To) && !Has(before, c.To))
    {
      AddFace(before, c.To, c.Apex, RadiusOf(before, c.To, c.Apex));
    }
  }

  double RadiusOf(Index a, Index b, Index c) const
  {
    double radius = 0.0;
    ForFacetsAt(a, b, [&](std::uint32_t f, Index third) {
      radius = third == c ? Delaunay.Facets()[f].Radius : radius;
    });
    return radius;
  }

  // Whether the boundary edge from -> to and the point apex are on one boundary cycle: three
  // walks in step (on from `to`, back from `from`, on round the apex's own cycle), so that the
  // cost is the shortest way round.
  bool OnOneBoundaryCycle(Index to, Index apex, Index from) const
  {
    Index ahead = to, behind = from, round = apex;
    for (std::size_t steps = 0; steps < Points.size(); ++steps)
    {
      if (ahead == apex || behind == apex || round == from || round == to)
      {
        return true;
      }
      if (Out[Slot(ahead)].empty() || In[Slot(behind)].empty() || Out[Slot(round)].empty())
      {
        return false;
      }
      ahead = Out[Slot(ahead)].front();
      behind = In[Slot(behind)].front();
      round = Out[Slot(round)].front();
      if (ahead == from || round == apex)
      {
        return false; // round the edge's cycle, or the apex's, without meeting the other
      }
    }
    return false;
  }

  // Whether the join `c` at a boundary point is closed at once by the ear on one side of its
  // apex: the facet the join's new boundary edge there would take next (no worse a candidate
  // than the join) is {a, apex, b}, and it meets the boundary edge beyond without folding or
  // a jump in size.
  bool ClosesAtOnce(const Candidate& c, bool afterSide, Index beyond) const
  {
    const Evaluation next = afterSide ? Evaluate(c.From, c.Apex, c.To, c.Radius)
                                      : Evaluate(c.Apex, c.To, c.From, c.Radius);
    if (next.Kind != Evaluation::Ready || next.Best.Apex != beyond ||
      std::tie(next.Best.Class, next.Best.Value) > std::tie(c.Class, c.Value))
    {
      return false;
    }
    // the boundary edge the ear meets, and the face across it
    const Index edgeFrom = afterSide ? c.Apex : beyond;
    const Index edgeTo = afterSide ? beyond : c.Apex;
    const std::uint32_t across = HalfEdges.at(Key(edgeFrom, edgeTo));
    const Vector3 acrossNormal =
      Normal(edgeFrom, edgeTo, ThirdCorner(Faces[across], edgeFrom, edgeTo));
    const Vector3 earNormal =
      afterSide ? Normal(beyond, c.Apex, c.From) : Normal(beyond, c.To, c.Apex);
    return earNormal.dot(acrossNormal) > CosBeta ||
      Squared(next.Best.Radius) <= RadiusRatio * Squared(FaceRadius[across]);
  }

  struct Evaluation
  {
    enum
    {
      None,    // no facet: the edge is on the border
      Ready,   // Best may go in now
      Waiting, // Best needs the radius bound raised to Needed
    } Kind = None;
    Candidate Best;
    double Needed = 0.0;
  };

  // The most plausible candidate of the boundary edge from -> to of the face (from, to, apex)
  // of `radius`: the smallest facet that could join there without folding back.
  Evaluation Evaluate(Index from, Index to, Index apex, double radius) const
  {
    const Vector3 normal = Normal(from, to, apex);
    Evaluation result;
    Candidate& best = result.Best;
    bool found = false;
    double bestTurn = 0.0;
    ForFacetsAt(from, to, [&](std::uint32_t f, Index other) {
      if (other == apex || IsInterior(other) || Has(from, other) || Has(other, to))
      {
        return;
      }
      const double cosTurn = normal.dot(Normal(to, from, other));
      if (cosTurn <= CosSliverTurn)
      {
        return;
      }
      const DelaunayFacet& facet = Delaunay.Facets()[f];
      if (!found || std::tie(facet.Radius, facet.Corners) < std::tie(best.Radius, best.Corners))
      {
        found = true;
        best.Radius = facet.Radius;
        best.Corners = facet.Corners;
        best.Apex = other;
        bestTurn = cosTurn;
      }
    });
    if (!found)
    {
      return result;
    }
    const Vector3& p = Points[Slot(from)];
    const Vector3& q = Points[Slot(to)];
    const Vector3& r = Points[Slot(best.Apex)];
    const auto cosAngle = [](const Vector3& u, const Vector3& v) {
      return u.dot(v) / (u.norm() * v.norm());
    };
    if (cosAngle(q - p, r - p) < CosBorderAngle || cosAngle(p - q, r - q) < CosBorderAngle)
    {
      return result; // the edge is on the border of the sampling
    }
    best.From = from;
    best.To = to;
    if (bestTurn > CosBeta)
    {
      best.Value = best.Radius;
    }
    else
    {
      best.Class = 1;
      best.Value = -bestTurn;
      result.Needed = Squared(best.Radius / radius);
      if (result.Needed > RadiusRatio)
      {
        result.Kind = Evaluation::Waiting;
        return result;
      }
    }
    result.Kind = Evaluation::Ready;
    return result;
  }

  // queues the boundary edge's candidate, or sets it aside until the radius bound rises
  void Schedule(Index from, Index to)
  {
    const std::uint32_t stamp = ++Stamps[Key(from, to)];
    const std::uint32_t face = HalfEdges.at(Key(from, to));
    Evaluation e = Evaluate(from, to, ThirdCorner(Faces[face], from, to), FaceRadius[face]);
    if (e.Kind == Evaluation::Ready)
    {
      e.Best.Stamp = stamp;
      Queue.push(e.Best);
    }
    else if (e.Kind == Evaluation::Waiting)
    {
      NeededRatio = std::min(NeededRatio, e.Needed);
      StandBy.emplace_back(from, to);
    }
  }

  void AddFace(Index a, Index b, Index c, double radius)
  {
    const std::array<Index, 3> face{ a, b, c };
    const auto index = static_cast<std::uint32_t>(Faces.size());
    Faces.push_back(face);
    FaceRadius.push_back(radius);
    std::vector<std::pair<Index, Index>> opened;
    for (int k = 0; k < 3; ++k)
    {
      const Index from = face[static_cast<std::size_t>(k)];
      const Index to = face[static_cast<std::size_t>((k + 1) % 3)];
      HalfEdges.emplace(Key(from, to), index);
      ++FaceCount[Slot(from)];
      if (Has(to, from))
      {
        Remove(Out[Slot(to)], from); // the edge is inside now
        Remove(In[Slot(from)], to);
      }
      else
      {
        Out[Slot(from)].push_back(to);
        In[Slot(to)].push_back(from);
        opened.emplace_back(from, to);
      }
    }
    for (const auto& [from, to] : opened)
    {
      Schedule(from, to);
    }
    for (const Index v : face)
    {
      std::vector<std::pair<Index, Index>> waiting;
      waiting.swap(Requests[Slot(v)]);
      for (const auto& [from, to] : waiting)
      {
        if (IsBoundary(from, to))
        {
          Schedule(from, to); // the boundary at the apex it waited for has changed
        }
      }
    }
  }

  // Holes of three edges (left where the facet there is no Delaunay facet or too obtuse) are
  // closed: the surface is meant to pass there.
  void CloseTriangularHoles(std::size_t firstFace)
  {
    std::vector<std::pair<Index, Index>> boundary;
    for (std::size_t f = firstFace; f < Faces.size(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const Index from = Faces[f][static_cast<std::size_t>(k)];
        const Index to = Faces[f][static_cast<std::size_t>((k + 1) % 3)];
        if (IsBoundary(from, to))
        {
          boundary.emplace_back(from, to);
        }
      }
    }
    std::sort(boundary.begin(), boundary.end());
    for (const auto& [a, b] : boundary)
    {
      if (!IsBoundary(a, b) || Out[Slot(b)].size() != 1)
      {
        continue;
      }
      const Index c = Out[Slot(b)].front();
      if (c != a && Out[Slot(c)].size() == 1 && Out[Slot(c)].front() == a && !Has(a, c) &&
        !Has(c, b))
      {
        AddFace(b, a, c, 0.0);
      }
    }
  }

  static void Remove(std::vector<Index>& list, Index v)
  {
    const auto at = std::find(list.begin(), list.end(), v);
    if (at != list.end())
    {
      list.erase(at);
    }
  }

  const Points3& Points;
  const DelaunayFacets& Delaunay;
  std::vector<std::array<Index, 3>> Faces;
  std::vector<double> FaceRadius;
  std::unordered_map<std::uint64_t, std::uint32_t> HalfEdges; // (from, to) -> its face
  std::unordered_map<std::uint64_t, std::uint32_t> Stamps;    // a boundary edge's latest candidate
  std::vector<int> FaceCount;                                 // faces at each point
  std::vector<std::vector<Index>> Out, In;                    // boundary edges leaving, entering
  std::vector<std::vector<std::pair<Index, Index>>>
    Requests;                                   // edges waiting for a point's boundary
  std::vector<std::pair<Index, Index>> StandBy; // edges waiting for a higher bound
  double RadiusRatio = FirstRadiusRatio;
  double NeededRatio = std::numeric_limits<double>::infinity();
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> Queue;
};
} // namespace

std::vector<std::array<Index, 3>> GrowAdvancingFront(
  const Points3& points, const DelaunayFacets& delaunay)
{
  return AdvancingFront(points, delaunay).Run();
}

} // namespace pointdetail
