#include "PatchGraph.h"

#include "Parallel.h"

#include <algorithm>
#include <atomic>
#include <memory>

namespace pointdetail::patch
{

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

} // namespace pointdetail::patch
