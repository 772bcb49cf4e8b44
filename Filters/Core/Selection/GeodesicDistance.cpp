#include "GeodesicDistance.h"

#include <functional>
#include <queue>
#include <utility>

namespace pointdetail::patch
{

ShortestPaths ComputeShortestPaths(const Graph& graph, const Neighborhood& hood,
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

} // namespace pointdetail::patch
