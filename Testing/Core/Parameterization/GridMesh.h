// PointDetail core tests: a regular grid mesh with its own parameters, for the checks of folds.
#pragma once

#include "Types.h"

#include <array>
#include <vector>

namespace pointdetail::fixtures
{

// a regular n x n grid over the unit square, gently bent (z = 0.1 u v), its cells split into two
// triangles each (counter-clockwise in UV), its parameters the grid's own
struct GridMesh
{
  Points3 Points;
  Points2 UV;
  std::vector<std::array<Index, 3>> Triangles;
  std::vector<char> Border;
};

inline GridMesh MakeGridMesh(int n)
{
  GridMesh mesh;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double u = double(i) / (n - 1), v = double(j) / (n - 1);
      mesh.Points.emplace_back(u, v, 0.1 * u * v);
      mesh.UV.emplace_back(u, v);
      mesh.Border.push_back(i == 0 || j == 0 || i == n - 1 || j == n - 1);
    }
  }
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const Index a = i + j * n, b = a + 1, c = a + n, d = c + 1;
      mesh.Triangles.push_back({ a, b, d });
      mesh.Triangles.push_back({ a, d, c });
    }
  }
  return mesh;
}

} // namespace pointdetail::fixtures
