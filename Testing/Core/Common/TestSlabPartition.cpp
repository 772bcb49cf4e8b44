#include "Error.h"
#include "SlabPartition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace pointdetail;

namespace
{
// The points of each slab when `coordinates` are cut into `parts` by their histogram.
std::vector<int> SlabCounts(const std::vector<double>& coordinates, int parts, std::size_t bins)
{
  const auto [low, high] = std::minmax_element(coordinates.begin(), coordinates.end());
  std::vector<double> histogram(bins, 0.0);
  for (double x : coordinates)
  {
    histogram[SlabPartition::Bin(x, *low, *high, bins)] += 1.0;
  }
  const SlabPartition slabs(*low, *high, histogram, parts);
  std::vector<int> counts(static_cast<std::size_t>(parts), 0);
  for (double x : coordinates)
  {
    ++counts[static_cast<std::size_t>(slabs.SlabOf(x))];
  }
  return counts;
}
} // namespace

TEST(SlabPartition, UnevenDensityGivesSlabsOfAboutEqualCounts)
{
  // nine points in ten in the first fifth of the range
  std::mt19937 random(3);
  std::uniform_real_distribution<double> dense(0.0, 0.2), sparse(0.2, 1.0);
  std::vector<double> x;
  for (int i = 0; i < 90000; ++i)
  {
    x.push_back(dense(random));
  }
  for (int i = 0; i < 10000; ++i)
  {
    x.push_back(sparse(random));
  }
  for (int parts : { 2, 3, 4, 7 })
  {
    const std::vector<int> counts = SlabCounts(x, parts, 4096);
    for (int count : counts)
    {
      // off by at most a bin's share of the dense part (90000 / 820 bins)
      EXPECT_NEAR(count, 100000.0 / parts, 200.0) << parts << " parts";
    }
  }
}

TEST(SlabPartition, SlabsFollowTheAxisInOrder)
{
  std::vector<double> histogram(100);
  std::iota(histogram.begin(), histogram.end(), 1.0);
  const SlabPartition slabs(-1.0, 3.0, histogram, 5);
  int last = 0;
  for (int k = 0; k <= 400; ++k)
  {
    const int slab = slabs.SlabOf(-1.0 + 0.01 * k);
    EXPECT_GE(slab, last);
    last = slab;
  }
  EXPECT_EQ(slabs.SlabOf(-1.0), 0);
  EXPECT_EQ(slabs.SlabOf(3.0), 4);
  // outside the range: the end slabs
  EXPECT_EQ(slabs.SlabOf(-10.0), 0);
  EXPECT_EQ(slabs.SlabOf(10.0), 4);
}

TEST(SlabPartition, PointsAtOnePlaceShareTheMiddleSlab)
{
  // every point at one coordinate (a zero extent): one bin, counted off to its middle, which
  // falls in the middle slab of four
  std::vector<double> histogram(64, 0.0);
  histogram[SlabPartition::Bin(0.5, 0.5, 0.5, 64)] = 1000.0;
  EXPECT_EQ(SlabPartition::Bin(0.5, 0.5, 0.5, 64), 0u);
  const SlabPartition slabs(0.5, 0.5, histogram, 4);
  EXPECT_EQ(slabs.SlabOf(0.5), 2);
  // two equal clumps at the ends of the range: each to one half, whatever their order
  std::vector<double> ends(64, 0.0);
  ends.front() = ends.back() = 500.0;
  const SlabPartition halves(0.0, 1.0, ends, 2);
  EXPECT_EQ(halves.SlabOf(0.0), 0);
  EXPECT_EQ(halves.SlabOf(1.0), 1);
}

TEST(SlabPartition, RefusesNoPartsOrNoBins)
{
  EXPECT_THROW(SlabPartition(0.0, 1.0, std::vector<double>(8, 1.0), 0), Error);
  EXPECT_THROW(SlabPartition(0.0, 1.0, std::vector<double>(), 2), Error);
}
