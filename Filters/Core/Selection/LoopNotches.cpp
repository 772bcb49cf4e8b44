#include "LoopNotches.h"

#include "PositionOrder.h"

#include <algorithm>
#include <queue>
#include <unordered_map>

namespace pointdetail
{

std::vector<std::array<Index, 3>> NotchFaces(const PatchSelection& patch)
{
  const auto& faces = patch.Faces;
  std::vector<std::array<Index, 3>> notches;
  const std::size_t loopLength = patch.BoundaryLoop.size();
  if (faces.empty() || loopLength < 4 || patch.FaceVertex.size() != patch.PatchIds.size())
  {
    return notches;
  }
  std::unordered_map<Index, Index> loopAt; // face vertex -> position on the loop
  for (std::size_t k = 0; k < loopLength; ++k)
  {
    loopAt[patch.FaceVertex[static_cast<std::size_t>(patch.BoundaryLoop[k])]] =
      static_cast<Index>(k);
  }
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> edges;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      edges[EdgeKey(faces[f][c], faces[f][(c + 1) % 3])].push_back(f);
    }
  }
  // the chords, in order (the notches come alike every run)
  std::vector<std::uint64_t> chords;
  for (const auto& [key, around] : edges)
  {
    const auto a = loopAt.find(static_cast<Index>(key >> 32));
    const auto b = loopAt.find(static_cast<Index>(key & 0xffffffffu));
    if (around.size() != 2 || a == loopAt.end() || b == loopAt.end())
    {
      continue;
    }
    const Index gap =
      (a->second - b->second + static_cast<Index>(loopLength)) % static_cast<Index>(loopLength);
    if (gap != 1 && gap != static_cast<Index>(loopLength) - 1)
    {
      chords.push_back(key);
    }
  }
  std::sort(chords.begin(), chords.end());
  std::vector<char> cut(faces.size(), 0);
  const std::size_t limit = faces.size() / 4;
  for (const std::uint64_t chord : chords)
  {
    // both sides flooded a face at a time, without crossing the chord: the side that runs out
    // first is the smaller one
    const auto& two = edges.at(chord);
    std::vector<std::size_t> side[2];
    std::queue<std::size_t> front[2];
    std::unordered_map<std::size_t, int> reached;
    for (int s = 0; s < 2; ++s)
    {
      front[s].push(two[static_cast<std::size_t>(s)]);
      reached[two[static_cast<std::size_t>(s)]] = s;
    }
    int small = -1;
    while (small < 0)
    {
      for (int s = 0; s < 2 && small < 0; ++s)
      {
        if (front[s].empty())
        {
          small = s;
          break;
        }
        const std::size_t f = front[s].front();
        front[s].pop();
        side[s].push_back(f);
        for (int c = 0; c < 3; ++c)
        {
          const std::uint64_t key = EdgeKey(faces[f][c], faces[f][(c + 1) % 3]);
          if (key == chord)
          {
            continue;
          }
          for (const std::size_t g : edges.at(key))
          {
            if (reached.emplace(g, s).second)
            {
              front[s].push(g);
            }
          }
        }
      }
      if (small < 0 && side[0].size() > limit && side[1].size() > limit)
      {
        break; // a neck, no notch
      }
    }
    if (small < 0)
    {
      continue;
    }
    const bool deep = std::any_of(side[small].begin(), side[small].end(), [&](std::size_t f) {
      return std::any_of(
        faces[f].begin(), faces[f].end(), [&](Index v) { return !loopAt.count(v); });
    });
    if (deep && side[small].size() <= limit)
    {
      for (const std::size_t f : side[small])
      {
        cut[f] = 1;
      }
    }
  }
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (cut[f])
    {
      notches.push_back(faces[f]);
    }
  }
  return notches;
}

} // namespace pointdetail
