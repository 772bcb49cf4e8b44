#include "SurveyGroundTruth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <unordered_map>

namespace pointdetail::survey
{
namespace
{

std::uint64_t EdgeKey(Index a, Index b)
{
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

struct UnionFind
{
  std::vector<Index> Parent;
  explicit UnionFind(std::size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), Index(0));
  }
  Index Find(Index i)
  {
    while (this->Parent[static_cast<std::size_t>(i)] != i)
    {
      i = this->Parent[static_cast<std::size_t>(i)] =
        this->Parent[static_cast<std::size_t>(this->Parent[static_cast<std::size_t>(i)])];
    }
    return i;
  }
  void Join(Index a, Index b)
  {
    this->Parent[static_cast<std::size_t>(this->Find(a))] = this->Find(b);
  }
};

// the faces of every edge, by the edge's key
std::unordered_map<std::uint64_t, std::vector<Index>> EdgeFaces(const Triangles& faces)
{
  std::unordered_map<std::uint64_t, std::vector<Index>> edges;
  edges.reserve(faces.size() * 2);
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      edges[EdgeKey(faces[f][c], faces[f][(c + 1) % 3])].push_back(static_cast<Index>(f));
    }
  }
  return edges;
}

// how many boundary loops the edges of one face form, or -1 where a vertex has more than two
Index CountBoundaryLoops(const std::vector<std::pair<Index, Index>>& boundary)
{
  std::unordered_map<Index, std::vector<Index>> around;
  for (const auto& [a, b] : boundary)
  {
    around[a].push_back(b);
    around[b].push_back(a);
  }
  for (const auto& [vertex, next] : around)
  {
    if (next.size() != 2)
    {
      return -1;
    }
  }
  std::unordered_map<Index, bool> visited;
  Index loops = 0;
  for (const auto& [start, next] : around)
  {
    if (visited[start])
    {
      continue;
    }
    ++loops;
    Index previous = -1, current = start;
    while (!visited[current])
    {
      visited[current] = true;
      const auto& n = around[current];
      const Index step = n[0] != previous ? n[0] : n[1];
      previous = current;
      current = step;
    }
  }
  return loops;
}

} // namespace

std::string NonManifoldReason(const TriangleMesh& mesh)
{
  for (const auto& f : mesh.Faces)
  {
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0])
    {
      return "a face with a repeated vertex";
    }
  }
  for (const auto& [key, faces] : EdgeFaces(mesh.Faces))
  {
    if (faces.size() > 2)
    {
      return "an edge of " + std::to_string(faces.size()) + " faces";
    }
  }
  return {};
}

std::vector<double> EdgeGeodesics(const TriangleMesh& mesh, Index seed)
{
  std::vector<std::vector<Index>> neighbors(mesh.Points.size());
  for (const auto& f : mesh.Faces)
  {
    for (int c = 0; c < 3; ++c)
    {
      neighbors[static_cast<std::size_t>(f[c])].push_back(f[(c + 1) % 3]);
      neighbors[static_cast<std::size_t>(f[(c + 1) % 3])].push_back(f[c]);
    }
  }
  std::vector<double> distance(mesh.Points.size(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, Index>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> front;
  distance[static_cast<std::size_t>(seed)] = 0.0;
  front.emplace(0.0, seed);
  while (!front.empty())
  {
    const auto [d, i] = front.top();
    front.pop();
    if (d > distance[static_cast<std::size_t>(i)])
    {
      continue;
    }
    for (const Index j : neighbors[static_cast<std::size_t>(i)])
    {
      const double through = d +
        (mesh.Points[static_cast<std::size_t>(i)] - mesh.Points[static_cast<std::size_t>(j)])
          .norm();
      if (through < distance[static_cast<std::size_t>(j)])
      {
        distance[static_cast<std::size_t>(j)] = through;
        front.emplace(through, j);
      }
    }
  }
  return distance;
}

Triangles FacesWithin(const TriangleMesh& mesh, const std::vector<double>& distance, double radius)
{
  Triangles inside;
  for (const auto& f : mesh.Faces)
  {
    if (std::all_of(f.begin(), f.end(),
          [&](Index v) { return distance[static_cast<std::size_t>(v)] <= radius; }))
    {
      inside.push_back(f);
    }
  }
  return inside;
}

DiskVerdict CheckDisk(const Triangles& faces)
{
  DiskVerdict verdict;
  if (faces.empty())
  {
    verdict.Why = "no faces";
    return verdict;
  }
  std::unordered_map<Index, std::vector<Index>> vertexFaces;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    for (const Index v : faces[f])
    {
      vertexFaces[v].push_back(static_cast<Index>(f));
    }
  }
  verdict.Vertices = static_cast<Index>(vertexFaces.size());
  const auto edges = EdgeFaces(faces);
  UnionFind parts(faces.size());
  std::vector<std::pair<Index, Index>> boundary;
  for (const auto& [key, around] : edges)
  {
    if (around.size() > 2)
    {
      verdict.Why = "an edge of " + std::to_string(around.size()) + " faces";
      return verdict;
    }
    if (around.size() == 2)
    {
      parts.Join(around[0], around[1]);
    }
    else
    {
      boundary.emplace_back(static_cast<Index>(key >> 32), static_cast<Index>(key & 0xffffffffu));
    }
  }
  Index components = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    components += parts.Find(static_cast<Index>(f)) == static_cast<Index>(f) ? 1 : 0;
  }
  if (components > 1)
  {
    verdict.Why = "falls into " + std::to_string(components) + " parts";
    return verdict;
  }
  // every vertex's faces one fan: joined across the edges at the vertex
  for (const auto& [v, around] : vertexFaces)
  {
    UnionFind fan(around.size());
    for (std::size_t a = 0; a < around.size(); ++a)
    {
      for (std::size_t b = a + 1; b < around.size(); ++b)
      {
        int shared = 0;
        for (const Index x : faces[static_cast<std::size_t>(around[a])])
        {
          shared += std::count(faces[static_cast<std::size_t>(around[b])].begin(),
                      faces[static_cast<std::size_t>(around[b])].end(), x) > 0
            ? 1
            : 0;
        }
        if (shared >= 2)
        {
          fan.Join(static_cast<Index>(a), static_cast<Index>(b));
        }
      }
    }
    for (std::size_t a = 1; a < around.size(); ++a)
    {
      if (fan.Find(static_cast<Index>(a)) != fan.Find(0))
      {
        verdict.Why = "a pinched vertex";
        return verdict;
      }
    }
  }
  const Index loops = CountBoundaryLoops(boundary);
  const Index euler =
    verdict.Vertices - static_cast<Index>(edges.size()) + static_cast<Index>(faces.size());
  if (loops < 0)
  {
    verdict.Why = "a pinched boundary";
  }
  else if (loops == 0)
  {
    verdict.Why = "a closed surface";
  }
  else if (loops > 1)
  {
    verdict.Why = std::to_string(loops - 1) + " hole(s)";
  }
  else if (euler != 1)
  {
    verdict.Why = "handles (Euler characteristic " + std::to_string(euler) + ")";
  }
  verdict.Disk = verdict.Why.empty();
  return verdict;
}

FoldCount CountFolds(
  const Triangles& faces, const Points2& uv, const std::vector<char>& onLoop, const Points3& shape)
{
  // orient the faces alike: a neighbour across an edge runs that edge the other way
  const auto edges = EdgeFaces(faces);
  std::vector<int> sign(faces.size(), 0);
  std::vector<Index> part(faces.size(), -1);
  auto runs = [&](Index f, Index a, Index b) {
    const Triangle& t = faces[static_cast<std::size_t>(f)];
    for (int c = 0; c < 3; ++c)
    {
      if (t[c] == a && t[(c + 1) % 3] == b)
      {
        return true;
      }
    }
    return false;
  };
  Index parts = 0;
  for (std::size_t start = 0; start < faces.size(); ++start)
  {
    if (sign[start] != 0)
    {
      continue;
    }
    sign[start] = 1;
    part[start] = parts;
    std::queue<Index> queue;
    queue.push(static_cast<Index>(start));
    while (!queue.empty())
    {
      const Index f = queue.front();
      queue.pop();
      const Triangle& t = faces[static_cast<std::size_t>(f)];
      for (int c = 0; c < 3; ++c)
      {
        const Index a = t[c], b = t[(c + 1) % 3];
        for (const Index g : edges.at(EdgeKey(a, b)))
        {
          if (g == f || sign[static_cast<std::size_t>(g)] != 0)
          {
            continue;
          }
          // f runs a->b in its orientation sign; g agrees when it runs b->a in its own
          const int fRuns = sign[static_cast<std::size_t>(f)];
          sign[static_cast<std::size_t>(g)] = runs(g, b, a) ? fRuns : -fRuns;
          part[static_cast<std::size_t>(g)] = parts;
          queue.push(g);
        }
      }
    }
    ++parts;
  }
  // the turn of every counted face in UV, and each part's majority
  std::vector<double> turn(faces.size(), 0.0);
  std::vector<char> counted(faces.size(), 0);
  std::vector<double> majority(static_cast<std::size_t>(parts), 0.0);
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    const Triangle& t = faces[f];
    const auto at = [&](int c) { return static_cast<std::size_t>(t[c]); };
    if (onLoop[at(0)] && onLoop[at(1)] && onLoop[at(2)])
    {
      continue;
    }
    const Vector3 e = shape[at(1)] - shape[at(0)], g = shape[at(2)] - shape[at(0)];
    if (e.cross(g).norm() <= SliverRatio * (e.squaredNorm() + g.squaredNorm()))
    {
      continue;
    }
    const Vector2 p = uv[at(1)] - uv[at(0)], q = uv[at(2)] - uv[at(0)];
    turn[f] = sign[f] * (p.x() * q.y() - p.y() * q.x());
    counted[f] = 1;
    majority[static_cast<std::size_t>(part[f])] += turn[f] > 0 ? 1.0 : (turn[f] < 0 ? -1.0 : 0.0);
  }
  FoldCount count;
  count.FoldedFaces.assign(faces.size(), 0);
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (!counted[f])
    {
      continue;
    }
    ++count.Checked;
    const double way = majority[static_cast<std::size_t>(part[f])] >= 0 ? 1.0 : -1.0;
    count.FoldedFaces[f] = turn[f] * way > 0 ? 0 : 1;
    count.Folded += count.FoldedFaces[f];
  }
  return count;
}

std::vector<char> WithCopiesOnLoop(const Points3& points, std::vector<char> onLoop)
{
  std::map<std::array<double, 3>, char> atLoop;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    atLoop[{ points[i].x(), points[i].y(), points[i].z() }] |= onLoop[i];
  }
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    onLoop[i] = atLoop[{ points[i].x(), points[i].y(), points[i].z() }];
  }
  return onLoop;
}

} // namespace pointdetail::survey
