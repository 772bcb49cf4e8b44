// Faces wound alike: a mesh whose faces turn either way comes out with every face turning like
// its neighbours.
#include "FaceOrientation.h"
#include "FoldOverCount.h"

#include <gtest/gtest.h>

using namespace pointdetail;

namespace
{

// an n x n grid of the unit square, two faces a cell, all counter-clockwise
std::vector<std::array<Index, 3>> GridFaces(int n, Points2& uv)
{
  uv.clear();
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      uv.emplace_back(i / (n - 1.0), j / (n - 1.0));
    }
  }
  std::vector<std::array<Index, 3>> faces;
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const Index a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      faces.push_back({ a, b, c });
      faces.push_back({ a, c, d });
    }
  }
  return faces;
}

} // namespace

TEST(FaceOrientation, FacesTurningEitherWayComeOutWoundAlike)
{
  Points2 uv;
  auto faces = GridFaces(8, uv);
  // every third face reversed, the first kept
  for (std::size_t f = 1; f < faces.size(); f += 3)
  {
    std::swap(faces[f][0], faces[f][1]);
  }
  const FoldOverReport before = CountUVOrientationFlips(uv, faces);
  ASSERT_GT(before.Flipped, 0);
  EXPECT_EQ(WindFacesAlike(faces), before.Flipped);
  EXPECT_EQ(CountUVOrientationFlips(uv, faces).Flipped, 0);
  // already alike: nothing to do
  EXPECT_EQ(WindFacesAlike(faces), 0);
}

TEST(FaceOrientation, EachPartKeepsItsFirstFacesWinding)
{
  Points2 uv;
  auto faces = GridFaces(4, uv);
  const std::size_t first = faces.size();
  // a second grid apart, wound the other way throughout
  Points2 more;
  for (auto f : GridFaces(4, more))
  {
    faces.push_back({ f[0] + 16, f[2] + 16, f[1] + 16 });
  }
  const auto copy = faces;
  EXPECT_EQ(WindFacesAlike(faces), 0);
  EXPECT_EQ(faces, copy);
  EXPECT_EQ(faces.size(), 2 * first);
}
