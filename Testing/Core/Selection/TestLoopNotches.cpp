// Notches of a mesh patch's rim: the faces a chord of the loop cuts off with a vertex off the
// loop behind it, and nothing else (an ear, a plain disk).
#include "LoopNotches.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace pointdetail;

namespace
{

// a fan of 16 ring points round a centre (point 16), the ring the loop, and optionally, between
// ring points 0 and 1, an outer point P (17) on the loop, with (notch) or without (ear) an inner
// point Q (18) behind the chord 0-1
PatchSelection Fan(int extra)
{
  PatchSelection patch;
  const Index ring = 16, center = 16, p = 17, q = 18;
  for (Index v = 0; v < ring + 1 + extra; ++v)
  {
    patch.PatchIds.push_back(v);
    patch.FaceVertex.push_back(v);
  }
  for (Index k = 0; k < ring; ++k)
  {
    patch.Faces.push_back({ center, k, (k + 1) % ring });
  }
  patch.BoundaryLoop.push_back(0);
  if (extra == 1)
  {
    patch.Faces.push_back({ 0, p, 1 });
  }
  if (extra == 2)
  {
    patch.Faces.push_back({ 0, p, q });
    patch.Faces.push_back({ p, 1, q });
    patch.Faces.push_back({ 1, 0, q });
  }
  if (extra > 0)
  {
    patch.BoundaryLoop.push_back(p);
  }
  for (Index k = 1; k < ring; ++k)
  {
    patch.BoundaryLoop.push_back(k);
  }
  return patch;
}

} // namespace

TEST(LoopNotches, ANotchBehindAChordIsFound)
{
  const auto notches = NotchFaces(Fan(2));
  ASSERT_EQ(notches.size(), 3u);
  for (const auto& f : notches)
  {
    EXPECT_NE(std::find(f.begin(), f.end(), Index(18)), f.end())
      << "a face of the notch holds its inner point";
  }
}

TEST(LoopNotches, AnEarOrAPlainDiskHasNone)
{
  EXPECT_TRUE(NotchFaces(Fan(1)).empty()); // the ear's chord cuts off only the ear
  EXPECT_TRUE(NotchFaces(Fan(0)).empty());
}
