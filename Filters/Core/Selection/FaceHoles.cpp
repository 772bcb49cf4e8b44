#include "FaceHoles.h"

#include "DiskLikeness.h"

#include <algorithm>
#include <map>
#include <utility>

namespace pointdetail::patch
{

std::vector<std::vector<LocalIndex>> WideHoles(const Neighborhood& hood,
  const std::vector<std::array<LocalIndex, 3>>& faces, const std::vector<LocalIndex>& loop)
{
  std::vector<std::vector<LocalIndex>> holes;
  using Edge = std::pair<LocalIndex, LocalIndex>;
  auto undirected = [](LocalIndex a, LocalIndex b) { return a < b ? Edge(a, b) : Edge(b, a); };
  std::map<Edge, int> uses;
  for (const auto& f : faces)
  {
    for (std::size_t k = 0; k < 3; ++k)
    {
      ++uses[undirected(f[k], f[(k + 1) % 3])];
    }
  }
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    uses.erase(undirected(loop[k], loop[(k + 1) % loop.size()]));
  }
  // the other boundary edges, in groups joined at their points (ascending, so in an order of
  // the points)
  std::map<LocalIndex, std::vector<LocalIndex>> around;
  for (const auto& [edge, count] : uses)
  {
    if (count == 1)
    {
      around[edge.first].push_back(edge.second);
      around[edge.second].push_back(edge.first);
    }
  }
  std::map<LocalIndex, char> seen;
  for (const auto& start : around)
  {
    if (seen.count(start.first))
    {
      continue;
    }
    std::vector<LocalIndex> cycle{ start.first };
    seen[start.first] = 1;
    for (std::size_t c = 0; c < cycle.size(); ++c)
    {
      for (const LocalIndex w : around.at(cycle[c]))
      {
        if (!seen.count(w))
        {
          seen[w] = 1;
          cycle.push_back(w);
        }
      }
    }
    if (WiderThanAGap(hood, cycle))
    {
      holes.push_back(std::move(cycle));
    }
  }
  return holes;
}

namespace
{
// whether point v has a graph neighbour outside the disk
bool ReachesBeyond(const Graph& graph, const std::vector<char>& inDisk, LocalIndex v)
{
  const auto i = static_cast<std::size_t>(v);
  for (auto e = graph.Offsets[i]; e < graph.Offsets[i + 1]; ++e)
  {
    if (!inDisk[static_cast<std::size_t>(graph.Targets[static_cast<std::size_t>(e)])])
    {
      return true;
    }
  }
  return false;
}
} // namespace

bool IsRimComeRound(
  const Graph& graph, const std::vector<char>& inDisk, const std::vector<LocalIndex>& hole)
{
  const auto beyond = std::count_if(
    hole.begin(), hole.end(), [&](LocalIndex v) { return ReachesBeyond(graph, inDisk, v); });
  return 2 * static_cast<std::size_t>(beyond) > hole.size();
}

bool IsReconstructionGap(const Graph& graph, const std::vector<char>& inDisk,
  const std::vector<char>& isRim, const std::vector<LocalIndex>& hole)
{
  // points whose neighbours do not go all round, or reach beyond the disk
  const auto seen = std::count_if(hole.begin(), hole.end(), [&](LocalIndex v) {
    return isRim[static_cast<std::size_t>(v)] != 0 || ReachesBeyond(graph, inDisk, v);
  });
  return 2 * static_cast<std::size_t>(seen) <= hole.size();
}

} // namespace pointdetail::patch
