#include "PatchSelectionInput.h"

#include "Error.h"
#include "ErrorMessage.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace pointdetail::patch
{

void CheckInput(const Points3& points, const Points3& normals, const PatchSelectionOptions& options)
{
  const std::size_t n = points.size();
  if (n < MinimumPatchPoints)
  {
    throw Error(
      Message("patch selection needs at least ", MinimumPatchPoints, " points, the input has ", n));
  }
  if (!normals.empty() && normals.size() != n)
  {
    throw Error(Message("the input has ", normals.size(), " normals for ", n, " points"));
  }
  if (options.NumberOfNeighbors < 3)
  {
    throw Error(
      Message("the number of neighbours must be at least 3, not ", options.NumberOfNeighbors));
  }
  std::vector<char> bad(n, 0);
  ParallelFor(0, n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      bad[i] = !points[i].allFinite() || (!normals.empty() && !normals[i].allFinite());
    }
  });
  const auto first = std::find(bad.begin(), bad.end(), 1);
  if (first != bad.end())
  {
    const std::size_t i = static_cast<std::size_t>(first - bad.begin());
    throw Error(Message(points[i].allFinite() ? "the normal of point " : "point ", i,
      " has a NaN or infinite coordinate"));
  }
  for (const auto& f : options.Faces)
  {
    for (const Index v : f)
    {
      if (v < 0 || v >= static_cast<Index>(n))
      {
        throw Error(
          Message("a face uses the point ", v, ", which the input does not have (", n, " points)"));
      }
    }
  }
  if (!options.Marked.empty())
  {
    if (options.Marked.size() != n)
    {
      throw Error(
        Message("the selection marks ", options.Marked.size(), " values for ", n, " points"));
    }
    return; // the radius and the seed are not used
  }
  if (!std::isfinite(options.Radius) || !(options.Radius > 0.0))
  {
    throw Error(Message("the radius must be positive and finite, not ", options.Radius));
  }
  if (options.SeedId >= static_cast<Index>(n))
  {
    throw Error(
      Message("the seed id ", options.SeedId, " is not a point of the input (", n, " points)"));
  }
  if (options.SeedId < 0 && !options.SeedPoint.allFinite())
  {
    throw Error("the seed point has a NaN or infinite coordinate");
  }
}

} // namespace pointdetail::patch
