#include "FaceOrientation.h"

#include "PositionOrder.h"

#include <algorithm>
#include <queue>
#include <unordered_map>

namespace pointdetail
{

Index WindFacesAlike(std::vector<std::array<Index, 3>>& faces)
{
  const auto key = EdgeKey;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> edges;
  edges.reserve(2 * faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      edges[key(faces[f][c], faces[f][(c + 1) % 3])].push_back(f);
    }
  }
  auto runs = [&](std::size_t f, Index a, Index b) {
    for (int c = 0; c < 3; ++c)
    {
      if (faces[f][c] == a && faces[f][(c + 1) % 3] == b)
      {
        return true;
      }
    }
    return false;
  };
  std::vector<char> reached(faces.size(), 0);
  Index reversed = 0;
  for (std::size_t start = 0; start < faces.size(); ++start)
  {
    if (reached[start])
    {
      continue;
    }
    reached[start] = 1;
    std::queue<std::size_t> queue;
    queue.push(start);
    while (!queue.empty())
    {
      const std::size_t f = queue.front();
      queue.pop();
      for (int c = 0; c < 3; ++c)
      {
        const Index a = faces[f][c], b = faces[f][(c + 1) % 3];
        const auto& across = edges.at(key(a, b));
        if (across.size() != 2)
        {
          continue; // a boundary or non-manifold edge: no neighbour to agree with
        }
        const std::size_t g = across[0] == f ? across[1] : across[0];
        if (reached[g])
        {
          continue;
        }
        reached[g] = 1;
        if (runs(g, a, b)) // it runs f's edge the same way: turn it
        {
          std::swap(faces[g][1], faces[g][2]);
          ++reversed;
        }
        queue.push(g);
      }
    }
  }
  return reversed;
}

} // namespace pointdetail
