// LargeBuffer, the storage of a point table and a point grid: it keeps what it holds as it grows
// (by appends or by a resize), copies are independent, and Release hands the block over whole.
#include "LargeBuffer.h"

#include "Types.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <numeric>
#include <stdexcept>

namespace pointdetail
{
namespace
{

TEST(LargeBuffer, KeepsItsValuesAsItGrows)
{
  LargeBuffer<std::uint32_t> values;
  for (std::uint32_t i = 0; i < 100000; ++i)
  {
    values.push_back(i);
  }
  values.resize(3000000, 7u); // (past the huge-page size: another kind of block)
  ASSERT_EQ(values.size(), 3000000u);
  for (std::uint32_t i = 0; i < 100000; ++i)
    ASSERT_EQ(values[i], i);
  EXPECT_EQ(values[100000], 7u);
  EXPECT_EQ(values.back(), 7u);
  values.resize(10);
  EXPECT_EQ(values.size(), 10u);
  EXPECT_EQ(values.back(), 9u);
}

TEST(LargeBuffer, CopiesAreIndependentAndAppendsKeepPositions)
{
  LargeBuffer<Vector3> positions{ Vector3(1, 2, 3), Vector3(4, 5, 6) };
  LargeBuffer<Vector3> copy = positions;
  copy[0] = Vector3(-1, -1, -1);
  copy.emplace_back(7, 8, 9);
  EXPECT_EQ(positions.size(), 2u);
  EXPECT_EQ(positions[0], Vector3(1, 2, 3));
  ASSERT_EQ(copy.size(), 3u);
  EXPECT_EQ(copy[1], Vector3(4, 5, 6));
  EXPECT_EQ(copy.back(), Vector3(7, 8, 9));
  const Vector3 more[] = { Vector3(0, 0, 1), Vector3(0, 1, 0) };
  copy.insert(copy.end(), std::begin(more), std::end(more));
  EXPECT_EQ(copy.size(), 5u);
  EXPECT_EQ(copy[4], Vector3(0, 1, 0));
}

TEST(LargeBuffer, AppendsOfItsOwnValuesAreSafe)
{
  // at full room, the values appended are read before the old block goes
  LargeBuffer<std::uint64_t> values{ 1, 2 };
  for (int k = 0; k < 20; ++k)
  {
    values.push_back(values[0]);
    values.insert(values.end(), values.begin(), values.begin() + 1);
  }
  ASSERT_EQ(values.size(), 42u);
  EXPECT_EQ(values[1], 2u);
  for (std::size_t i = 2; i < values.size(); ++i)
    ASSERT_EQ(values[i], 1u) << i;
  values.assign(values.begin() + 1, values.begin() + 3);
  ASSERT_EQ(values.size(), 2u);
  EXPECT_EQ(values[0], 2u);
  EXPECT_THROW(values.insert(values.begin(), values.begin(), values.end()), std::invalid_argument);
}

TEST(LargeBuffer, ReleaseHandsTheBlockOver)
{
  LargeBuffer<double> values(5000000);
  std::iota(values.begin(), values.end(), 0.0);
  const double* data = values.data();
  double* block = values.Release();
  EXPECT_EQ(block, data);
  EXPECT_TRUE(values.empty());
  EXPECT_EQ(values.data(), nullptr);
  EXPECT_EQ(block[4999999], 4999999.0);
  std::free(block); // (as VTK's VTK_DATA_ARRAY_FREE does)
}

} // namespace
} // namespace pointdetail
