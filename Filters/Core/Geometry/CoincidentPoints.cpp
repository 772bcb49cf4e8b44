#include "CoincidentPoints.h"

#include "RadixSort.h"

#include <cstdint>
#include <cstring>

namespace pointdetail
{

namespace
{
// a well mixed 64-bit number of a position (-0 and 0 alike): equal positions get equal numbers
std::uint64_t PositionHash(const Vector3& p)
{
  std::uint64_t z = 0x9e3779b97f4a7c15ULL;
  for (int c = 0; c < 3; ++c)
  {
    std::uint64_t bits = 0;
    const double x = p[c] == 0.0 ? 0.0 : p[c];
    std::memcpy(&bits, &x, sizeof bits);
    z = (z ^ bits) + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
  }
  return z;
}
} // namespace

std::vector<Index> FirstAtSamePosition(const Points3& points)
{
  // the points by their positions' hash, each run of equal hashes in index order (the sort is
  // stable): within a run, the first point at a position is the first of the run there
  std::vector<std::uint64_t> hash(points.size());
  std::vector<Index> order(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    hash[i] = PositionHash(points[i]);
    order[i] = static_cast<Index>(i);
  }
  RadixSortByKey(hash, order);
  std::vector<Index> first(points.size());
  for (std::size_t begin = 0; begin < hash.size();)
  {
    std::size_t end = begin + 1;
    while (end < hash.size() && hash[end] == hash[begin])
    {
      ++end;
    }
    for (std::size_t k = begin; k < end; ++k)
    {
      const Index i = order[k];
      first[i] = i;
      for (std::size_t j = begin; j < k; ++j) // (a run is one point but for copies or collisions)
      {
        if (points[order[j]] == points[i])
        {
          first[i] = first[order[j]];
          break;
        }
      }
    }
    begin = end;
  }
  return first;
}

} // namespace pointdetail
