#include "Parallel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

using namespace pointdetail;

namespace
{
// terms of wildly different sizes, so that any change of the order of the additions shows
std::vector<double> Terms(std::size_t n)
{
  std::vector<double> terms(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    terms[i] =
      std::sin(0.37 * static_cast<double>(i)) * std::pow(10.0, static_cast<double>(i % 17));
  }
  return terms;
}

double Sum(const std::vector<double>& terms, std::size_t grain, std::size_t chunks)
{
  return ParallelReduce(
    std::size_t(0), terms.size(), 0.0,
    [&](std::size_t begin, std::size_t end) {
      double local = 0.0;
      for (std::size_t i = begin; i < end; ++i)
      {
        local += terms[i];
      }
      return local;
    },
    [](double& total, double part) { total += part; }, grain, chunks);
}

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

struct ThreadCount
{
  explicit ThreadCount(std::size_t n) { SetThreadCount(n); }
  ~ThreadCount() { SetThreadCount(0); }
};
} // namespace

TEST(ParallelReduce, TheSameSumBitForBitWhateverTheThreads)
{
  const auto terms = Terms(200000);
  double reference = 0.0;
  {
    const ThreadCount one(1);
    reference = Sum(terms, 1000, 64);
  }
  for (const std::size_t threads : { 2, 3, 7, 16 })
  {
    const ThreadCount count(threads);
    for (int run = 0; run < 5; ++run)
    {
      EXPECT_TRUE(SameBits(Sum(terms, 1000, 64), reference))
        << threads << " threads, run " << run << ": " << Sum(terms, 1000, 64) << " vs "
        << reference;
    }
  }
}

TEST(ParallelReduce, CombinesTheChunksInTheirOrder)
{
  // string concatenation does not commute: the chunks must come in range order
  const std::size_t n = 1000;
  const ThreadCount count(4);
  const auto text = ParallelReduce(
    std::size_t(0), n, std::vector<std::size_t>(),
    [](std::size_t begin, std::size_t end) {
      std::vector<std::size_t> part;
      for (std::size_t i = begin; i < end; ++i)
      {
        part.push_back(i);
      }
      return part;
    },
    [](std::vector<std::size_t>& total, const std::vector<std::size_t>& part) {
      total.insert(total.end(), part.begin(), part.end());
    },
    10, 7);
  ASSERT_EQ(text.size(), n);
  for (std::size_t i = 0; i < n; ++i)
  {
    ASSERT_EQ(text[i], i);
  }
}

TEST(ParallelReduce, SmallAndEmptyRanges)
{
  EXPECT_EQ(Sum({}, 10, 8), 0.0);
  EXPECT_EQ(Sum({ 2.5 }, 10, 8), 2.5);
  EXPECT_EQ(Sum({ 1.0, 2.0, 3.0 }, 1, 8), 6.0); // more chunks than terms asked: one per term
}

TEST(ThreadCount, HonoursVtkSmpMaxThreadsAndSharesTheCoresAmongTheRanksOfAMachine)
{
  auto count = [](std::map<std::string, std::string> variables, std::size_t cores) {
    return DefaultThreadCount(
      [&variables](const char* name) {
        const auto found = variables.find(name);
        return found == variables.end() ? nullptr : found->second.c_str();
      },
      cores);
  };
  EXPECT_EQ(count({}, 8), 8u);
  EXPECT_EQ(count({}, 0), 1u); // (a machine that does not say)
  EXPECT_EQ(count({ { "VTK_SMP_MAX_THREADS", "3" } }, 8), 3u);
  EXPECT_EQ(
    count({ { "VTK_SMP_MAX_THREADS", "3" }, { "OMPI_COMM_WORLD_LOCAL_SIZE", "4" } }, 8), 3u);
  EXPECT_EQ(count({ { "OMPI_COMM_WORLD_LOCAL_SIZE", "4" } }, 8), 2u);
  EXPECT_EQ(count({ { "MPI_LOCALNRANKS", "3" } }, 8), 2u);
  EXPECT_EQ(count({ { "OMPI_COMM_WORLD_LOCAL_SIZE", "16" } }, 8), 1u);
  // what is no positive whole number is not taken
  EXPECT_EQ(count({ { "VTK_SMP_MAX_THREADS", "lots" }, { "MPI_LOCALNRANKS", "-2" } }, 8), 8u);
  EXPECT_EQ(count({ { "VTK_SMP_MAX_THREADS", "0" } }, 8), 8u);
}
