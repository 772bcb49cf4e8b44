// PointDetail core: a minimal parallel-for over index ranges with std::thread.
//
// The core has no VTK, so it cannot use vtkSMPTools; this splits a range into one contiguous
// chunk per hardware thread, which is all the data-parallel loops here need.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pointdetail
{

/// Number of threads ParallelFor uses: SetThreadCount's, else DefaultThreadCount of this
/// process's environment and machine.
std::size_t GetThreadCount();

/// VTK_SMP_MAX_THREADS when it is set (as vtkSMPTools honours it), else the machine's cores
/// (`hardware`) shared among the MPI processes on it (OMPI_COMM_WORLD_LOCAL_SIZE,
/// MPI_LOCALNRANKS, MV2_COMM_WORLD_LOCAL_SIZE or SLURM_NTASKS_PER_NODE), at least one.
/// `environment` gives a variable's value, or null.
std::size_t DefaultThreadCount(
  const std::function<const char*(const char*)>& environment, std::size_t hardware);

/// 0 restores the default (hardware concurrency).
void SetThreadCount(std::size_t count);

/// Calls body(begin, end) on disjoint chunks covering [first, last), concurrently.
/// Ranges smaller than grainSize run on the calling thread. The first exception a chunk throws
/// is rethrown on the calling thread after all chunks have finished.
template <typename Body>
void ParallelFor(std::size_t first, std::size_t last, Body&& body, std::size_t grainSize = 4096)
{
  if (last <= first)
  {
    return;
  }
  const std::size_t count = last - first;
  const std::size_t threads = std::min(GetThreadCount(), (count + grainSize - 1) / grainSize);
  if (threads <= 1)
  {
    body(first, last);
    return;
  }
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto run = [&](std::size_t b, std::size_t e) {
    try
    {
      body(b, e);
    }
    catch (...)
    {
      std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure)
      {
        failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(threads - 1);
  const std::size_t chunk = (count + threads - 1) / threads;
  for (std::size_t t = 1; t < threads; ++t)
  {
    const std::size_t b = first + t * chunk;
    const std::size_t e = std::min(last, b + chunk);
    if (b < e)
    {
      workers.emplace_back(run, b, e);
    }
  }
  run(first, std::min(last, first + chunk));
  for (auto& worker : workers)
  {
    worker.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

/// Reduces [first, last): body(begin, end) gives the result of a chunk, combine(total, part)
/// adds a chunk's result into the total. The chunks are fixed by the range alone (at most
/// `maxChunks` of at least `grainSize`), never by the number of threads, and are combined in
/// their order: a floating-point sum comes out the same, bit for bit, run after run and on any
/// machine. A chunk result is held per chunk until the end: keep `maxChunks` small when it is
/// large.
template <typename T, typename Body, typename Combine>
T ParallelReduce(std::size_t first, std::size_t last, T identity, Body&& body, Combine&& combine,
  std::size_t grainSize = 4096, std::size_t maxChunks = 64)
{
  if (last <= first)
  {
    return identity;
  }
  const std::size_t count = last - first;
  const std::size_t chunks =
    std::max<std::size_t>(1, std::min(maxChunks, count / std::max<std::size_t>(1, grainSize)));
  const std::size_t size = (count + chunks - 1) / chunks;
  std::vector<T> parts(chunks, identity);
  ParallelFor(
    0, chunks,
    [&](std::size_t begin, std::size_t end) {
      for (std::size_t c = begin; c < end; ++c)
      {
        const std::size_t b = first + c * size;
        parts[c] = b < last ? body(b, std::min(last, b + size)) : identity;
      }
    },
    1);
  T total = std::move(identity);
  for (const T& part : parts)
  {
    combine(total, part);
  }
  return total;
}

} // namespace pointdetail
