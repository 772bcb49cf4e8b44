#include "FaceBoundaryLoop.h"
#include "LoopStart.h"

#include "CoincidentPoints.h"
#include "PositionOrder.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>

namespace pointdetail
{

namespace
{
using Face = std::array<Index, 3>;
using Edge = std::pair<Index, Index>;

Edge Undirected(Index a, Index b)
{
  return { std::min(a, b), std::max(a, b) };
}

// The faces using each undirected edge, in edge order: a sorted vector rather than a map (a
// mesh patch of a million points has three million edges).
class EdgeUses
{
public:
  explicit EdgeUses(const std::vector<Face>& faces)
  {
    this->Uses.reserve(3 * faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->Uses.push_back({ Undirected(faces[f][k], faces[f][(k + 1) % 3]), f });
      }
    }
    std::sort(this->Uses.begin(), this->Uses.end());
  }

  /// Calls visit(edge, first face, count of faces, position of the first) for every edge.
  template <typename Visit>
  void ForEach(Visit visit) const
  {
    for (std::size_t k = 0; k < this->Uses.size();)
    {
      std::size_t end = k + 1;
      while (end < this->Uses.size() && this->Uses[end].first == this->Uses[k].first)
      {
        ++end;
      }
      visit(this->Uses[k].first, k, end - k);
      k = end;
    }
  }

  std::size_t FaceAt(std::size_t position) const { return this->Uses[position].second; }

  /// The faces using `edge`.
  std::vector<std::size_t> Of(const Edge& edge) const
  {
    std::vector<std::size_t> faces;
    auto at =
      std::lower_bound(this->Uses.begin(), this->Uses.end(), std::make_pair(edge, std::size_t(0)));
    for (; at != this->Uses.end() && at->first == edge; ++at)
    {
      faces.push_back(at->second);
    }
    return faces;
  }

private:
  std::vector<std::pair<Edge, std::size_t>> Uses;
};

// Of `current` (or none: -1) and the corners of `face` (`except` left out), the lowest by position.
Index LowestCorner(const Points3& points, Index current, const Face& face, Index except)
{
  for (const Index v : face)
  {
    current = v != except && (current < 0 || LowerByPosition(points, v, current)) ? v : current;
  }
  return current;
}

// At a vertex where the boundary touches itself, the fans of faces round it (faces at the
// vertex joined through their edges at it) are joined only there: marks all but the largest
// in `drop` (a tie goes to the fan with the lowest point by position).
void DropSmallerFans(const std::vector<Face>& faces, const EdgeUses& uses, Index vertex,
  const Points3& points, std::vector<char>& drop)
{
  std::vector<std::size_t> around;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (std::find(faces[f].begin(), faces[f].end(), vertex) != faces[f].end())
    {
      around.push_back(f);
    }
  }
  std::vector<int> fan(around.size(), -1);
  int fans = 0;
  for (std::size_t start = 0; start < around.size(); ++start)
  {
    if (fan[start] >= 0)
    {
      continue;
    }
    std::vector<std::size_t> stack{ start };
    fan[start] = fans;
    while (!stack.empty())
    {
      const Face& f = faces[around[stack.back()]];
      stack.pop_back();
      for (Index other : f)
      {
        if (other == vertex)
        {
          continue;
        }
        for (std::size_t g : uses.Of(Undirected(vertex, other)))
        {
          const auto at = std::find(around.begin(), around.end(), g) - around.begin();
          if (fan[static_cast<std::size_t>(at)] < 0)
          {
            fan[static_cast<std::size_t>(at)] = fans;
            stack.push_back(static_cast<std::size_t>(at));
          }
        }
      }
    }
    ++fans;
  }
  std::vector<int> size(static_cast<std::size_t>(fans), 0);
  std::vector<Index> low(static_cast<std::size_t>(fans), -1);
  for (std::size_t k = 0; k < around.size(); ++k)
  {
    const auto f = static_cast<std::size_t>(fan[k]);
    ++size[f];
    low[f] = LowestCorner(points, low[f], faces[around[k]], vertex);
  }
  int largest = 0;
  for (int f = 1; f < fans; ++f)
  {
    const auto a = static_cast<std::size_t>(f), b = static_cast<std::size_t>(largest);
    largest = size[a] > size[b] || (size[a] == size[b] && LowerByPosition(points, low[a], low[b]))
      ? f
      : largest;
  }
  for (std::size_t k = 0; k < around.size(); ++k)
  {
    drop[around[k]] = drop[around[k]] || fan[k] != largest;
  }
}

// Of the faces not dropped, the part joined by edges that holds `seed` (the largest when no
// face holds it; a tie goes to the part with the lowest point by position). Empty when every
// face is dropped.
std::vector<Face> PartOfSeed(const std::vector<Face>& faces, const EdgeUses& uses,
  const std::vector<char>& drop, Index seed, const Points3& points)
{
  std::vector<std::size_t> part(faces.size());
  std::iota(part.begin(), part.end(), 0);
  auto find = [&](std::size_t x) {
    while (part[x] != x)
    {
      x = part[x] = part[part[x]];
    }
    return x;
  };
  uses.ForEach([&](const Edge&, std::size_t first, std::size_t count) {
    for (std::size_t k = 1; k < count; ++k)
    {
      const std::size_t f = uses.FaceAt(first), g = uses.FaceAt(first + k);
      if (!drop[f] && !drop[g])
      {
        part[find(g)] = find(f);
      }
    }
  });
  std::map<std::size_t, std::pair<std::size_t, Index>> sizes; // part -> its faces, its lowest point
  std::size_t kept = faces.size();
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (!drop[f])
    {
      auto& [count, low] = sizes.try_emplace(find(f), std::size_t(0), Index(-1)).first->second;
      ++count;
      low = LowestCorner(points, low, faces[f], -1);
    }
    const bool holdsSeed = std::find(faces[f].begin(), faces[f].end(), seed) != faces[f].end();
    kept = kept == faces.size() && !drop[f] && holdsSeed ? find(f) : kept;
  }
  if (kept == faces.size())
  {
    if (sizes.empty())
    {
      return {};
    }
    kept = std::max_element(sizes.begin(), sizes.end(), [&](const auto& x, const auto& y) {
      return x.second.first < y.second.first ||
        (x.second.first == y.second.first &&
          LowerByPosition(points, y.second.second, x.second.second));
    })->first;
  }
  std::vector<Face> remaining;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (!drop[f] && find(f) == kept)
    {
      remaining.push_back(faces[f]);
    }
  }
  return remaining;
}

// Where the boundary touches itself at a vertex (four boundary edges or more), the faces round
// it are fans joined only there: all but the largest fan go. Then the part of faces joined by
// edges that holds `seed` stays (the largest when no face holds it). Ties go to the fan or
// part with the lowest point by position. False on a non-manifold edge.
bool Unpinch(std::vector<Face>& faces, Index seed, const Points3& points)
{
  for (int round = 0; round < 16; ++round)
  {
    const EdgeUses uses(faces);
    std::map<Index, int> boundaryDegree;
    bool manifold = true;
    uses.ForEach([&](const Edge& edge, std::size_t, std::size_t count) {
      manifold = manifold && count <= 2;
      if (count == 1)
      {
        ++boundaryDegree[edge.first];
        ++boundaryDegree[edge.second];
      }
    });
    if (!manifold)
    {
      return false;
    }
    std::vector<char> drop(faces.size(), 0);
    bool pinched = false;
    for (const auto& [vertex, degree] : boundaryDegree)
    {
      if (degree > 2)
      {
        pinched = true;
        DropSmallerFans(faces, uses, vertex, points, drop);
      }
    }
    std::vector<Face> remaining = PartOfSeed(faces, uses, drop, seed, points);
    const bool changed = remaining.size() != faces.size();
    faces = std::move(remaining);
    if (faces.empty())
    {
      return false;
    }
    if (!pinched && !changed)
    {
      return true;
    }
  }
  return false;
}
} // namespace

FaceBoundary FaceBoundaryLoop(const Points3& points, const Points3& normals,
  std::vector<Face> faces, const std::vector<char>& preferred, Index seed)
{
  FaceBoundary result;
  if (faces.empty() || !Unpinch(faces, seed, points))
  {
    return result;
  }
  const EdgeUses uses(faces);
  // each boundary edge, with the way counter-clockwise (seen from the normals) runs along it:
  // the way its face turns it, that face's turning against the normals taken into account
  std::map<Index, std::vector<Index>> next;
  std::map<Edge, double> along; // > 0: counter-clockwise from the smaller position to the larger
  uses.ForEach([&](const Edge& edge, std::size_t first, std::size_t count) {
    if (count != 1)
    {
      return;
    }
    const Face& f = faces[uses.FaceAt(first)];
    const Vector3 turn = (points[f[1]] - points[f[0]]).cross(points[f[2]] - points[f[0]]);
    const double facing =
      turn.dot(normals[f[0]] + normals[f[1]] + normals[f[2]]) >= 0.0 ? 1.0 : -1.0;
    const int k = static_cast<int>(std::find(f.begin(), f.end(), edge.first) - f.begin());
    const bool forward = f[(k + 1) % 3] == edge.second;
    along[edge] = facing * (forward ? 1.0 : -1.0);
    next[edge.first].push_back(edge.second);
    next[edge.second].push_back(edge.first);
  });
  // the boundary's cycles; the outer one holds the most preferred points (then the most points)
  std::map<Index, char> seen;
  IndexList best;
  std::size_t bestPreferred = 0;
  for (const auto& [first, two] : next)
  {
    if (seen.count(first))
    {
      continue;
    }
    IndexList cycle{ first };
    seen[first] = 1;
    Index previous = -1;
    for (Index at = first;;)
    {
      const auto& both = next.at(at);
      const Index step = both[0] != previous ? both[0] : both[1];
      if (step == first || seen.count(step))
      {
        break;
      }
      cycle.push_back(step);
      seen[step] = 1;
      previous = at;
      at = step;
    }
    const std::size_t count =
      static_cast<std::size_t>(std::count_if(cycle.begin(), cycle.end(), [&](Index v) {
        return static_cast<std::size_t>(v) < preferred.size() &&
          preferred[static_cast<std::size_t>(v)];
      }));
    const auto lowestOf = [&](const IndexList& c) {
      return *std::min_element(
        c.begin(), c.end(), [&](Index a, Index b) { return LowerByPosition(points, a, b); });
    };
    if (count > bestPreferred || (count == bestPreferred && cycle.size() > best.size()) ||
      (count == bestPreferred && cycle.size() == best.size() && !best.empty() &&
        LowerByPosition(points, lowestOf(cycle), lowestOf(best))))
    {
      best = cycle;
      bestPreferred = count;
    }
  }
  if (next.empty())
  {
    result.Closed = true; // (a closed part: no boundary at all)
    result.Faces = std::move(faces);
    return result;
  }
  if (best.size() < 3)
  {
    return result;
  }
  std::rotate(best.begin(), std::min_element(best.begin(), best.end()), best.end());
  double agreement = 0.0;
  for (std::size_t k = 0; k < best.size(); ++k)
  {
    const Index a = best[k], b = best[(k + 1) % best.size()];
    const auto at = along.find(Undirected(a, b));
    if (at == along.end())
    {
      return result; // not a cycle of boundary edges
    }
    agreement += at->second * (a < b ? 1.0 : -1.0);
  }
  if (agreement < 0.0)
  {
    std::reverse(best.begin() + 1, best.end());
  }
  result.Loop = std::move(best);
  result.Faces = std::move(faces);
  return result;
}

Index UseFaceBoundary(
  PatchSelection& patch, const Points3& points, const std::vector<std::array<Index, 3>>& faces)
{
  const std::size_t n = patch.PatchIds.size();
  // coincident points (a mesh with a point per face corner) are one vertex of the faces: the
  // first of them
  const std::vector<Index> vertex = FirstAtSamePosition(points);
  std::vector<std::array<Index, 3>> joined;
  for (const auto& f : faces)
  {
    const std::array<Index, 3> j{ vertex[static_cast<std::size_t>(f[0])],
      vertex[static_cast<std::size_t>(f[1])], vertex[static_cast<std::size_t>(f[2])] };
    if (j[0] != j[1] && j[1] != j[2] && j[2] != j[0])
    {
      joined.push_back(j);
    }
  }
  std::vector<char> onLoop(n, 0);
  for (Index b : patch.BoundaryLoop)
  {
    onLoop[static_cast<std::size_t>(vertex[static_cast<std::size_t>(b)])] = 1;
  }
  const auto seedAt = std::find(patch.PatchIds.begin(), patch.PatchIds.end(), patch.SeedId);
  const Index seed = seedAt == patch.PatchIds.end()
    ? -1
    : vertex[static_cast<std::size_t>(seedAt - patch.PatchIds.begin())];
  if (std::none_of(joined.begin(), joined.end(), [&](const std::array<Index, 3>& f) {
        return std::find(f.begin(), f.end(), seed) != f.end();
      }))
  {
    return Unchanged; // (a seed in no face: the points' own patch)
  }
  const FaceBoundary boundary = FaceBoundaryLoop(points, patch.Normals, joined, onLoop, seed);
  if (boundary.Closed)
  {
    return ClosedPart;
  }
  IndexList loop = boundary.Loop;
  StartAtLowestPoint(loop, [&](Index v) { return points[static_cast<std::size_t>(v)]; });
  std::vector<char> inFace(n, 0);
  for (const auto& f : boundary.Faces)
  {
    for (Index v : f)
    {
      inFace[static_cast<std::size_t>(v)] = 1;
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    inFace[i] = inFace[static_cast<std::size_t>(vertex[i])];
  }
  if (loop.empty() || seed < 0 || !inFace[static_cast<std::size_t>(seed)])
  {
    return Unchanged;
  }
  // the points in faces, renumbered in their order
  std::vector<Index> position(n, -1);
  PatchSelection kept = patch;
  kept.PatchIds.clear();
  kept.Normals.clear();
  kept.GeodesicDistance.clear();
  kept.TangentCoordinates.clear();
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!inFace[i])
    {
      continue;
    }
    position[i] = static_cast<Index>(kept.PatchIds.size());
    kept.PatchIds.push_back(patch.PatchIds[i]);
    kept.Normals.push_back(patch.Normals[i]);
    kept.GeodesicDistance.push_back(patch.GeodesicDistance[i]);
    if (i < patch.TangentCoordinates.size())
    {
      kept.TangentCoordinates.push_back(patch.TangentCoordinates[i]);
    }
  }
  kept.BoundaryLoop.clear();
  for (Index v : loop)
  {
    kept.BoundaryLoop.push_back(position[static_cast<std::size_t>(v)]);
  }

  kept.FaceVertex.clear();
  for (std::size_t i = 0; i < n; ++i)
  {
    if (position[i] >= 0)
    {
      kept.FaceVertex.push_back(position[static_cast<std::size_t>(vertex[i])]);
    }
  }
  kept.Faces.clear();
  for (const auto& f : boundary.Faces)
  {
    std::array<Index, 3> g{ position[static_cast<std::size_t>(f[0])],
      position[static_cast<std::size_t>(f[1])], position[static_cast<std::size_t>(f[2])] };
    std::rotate(g.begin(), std::min_element(g.begin(), g.end()), g.end());
    kept.Faces.push_back(g);
  }
  std::sort(kept.Faces.begin(), kept.Faces.end());
  const Index dropped = static_cast<Index>(n - kept.PatchIds.size());
  patch = std::move(kept);
  return dropped;
}

} // namespace pointdetail
