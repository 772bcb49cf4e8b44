#include "PatchGraph.h"

#include "Parallel.h"
#include "PositionOrder.h"

#include <algorithm>
#include <atomic>
#include <memory>

namespace pointdetail::patch
{

namespace
{
// orders local points nearest to point i first, equals by position
auto NearerTo(const Neighborhood& hood, std::size_t i)
{
  return [&hood, i](LocalIndex a, LocalIndex b) {
    return NearerByPosition(hood.Points[i], hood.Points[static_cast<std::size_t>(a)],
      hood.Points[static_cast<std::size_t>(b)]);
  };
}
} // namespace

Graph BuildGraph(const Neighborhood& hood)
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
  // the reverse neighbours came in the order the threads placed them: put them nearest first,
  // equals by position, like the own ones, so that the walks over the graph do not depend on
  // the threads or on how the points are numbered
  ParallelFor(0, active, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      std::sort(graph.Targets.begin() + graph.Offsets[i] + own[i],
        graph.Targets.begin() + graph.Offsets[i + 1], NearerTo(hood, i));
    }
  });
  return graph;
}

void AddMeshEdges(Graph& graph, const Neighborhood& hood,
  const std::vector<std::array<Index, 3>>& faces, std::size_t inputCount)
{
  const std::size_t active = hood.ActiveCount;
  const std::vector<LocalIndex> localOf = LocalOfInput(hood, inputCount);
  std::vector<std::vector<LocalIndex>> extra(active);
  for (const auto& f : faces)
  {
    for (int c = 0; c < 3; ++c)
    {
      const LocalIndex a = localOf[static_cast<std::size_t>(f[c])];
      const LocalIndex b = localOf[static_cast<std::size_t>(f[(c + 1) % 3])];
      if (a >= 0 && b >= 0 && a != b && static_cast<std::size_t>(a) < active &&
        static_cast<std::size_t>(b) < active)
      {
        extra[static_cast<std::size_t>(a)].push_back(b);
        extra[static_cast<std::size_t>(b)].push_back(a);
      }
    }
  }
  Graph joined;
  joined.Offsets.assign(active + 1, 0);
  joined.Targets.reserve(graph.Targets.size());
  for (std::size_t i = 0; i < active; ++i)
  {
    const auto begin = graph.Targets.begin() + graph.Offsets[i];
    const auto end = graph.Targets.begin() + graph.Offsets[i + 1];
    joined.Targets.insert(joined.Targets.end(), begin, end);
    auto& more = extra[i];
    // nearest first, equals by position: the walks follow the geometry, not the numbering
    std::sort(more.begin(), more.end(), NearerTo(hood, i));
    more.erase(std::unique(more.begin(), more.end()), more.end());
    for (const LocalIndex t : more)
    {
      if (std::find(begin, end, t) == end)
      {
        joined.Targets.push_back(t);
      }
    }
    joined.Offsets[i + 1] = static_cast<std::int64_t>(joined.Targets.size());
  }
  graph = std::move(joined);
}

} // namespace pointdetail::patch
