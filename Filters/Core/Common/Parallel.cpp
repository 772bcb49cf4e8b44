#include "Parallel.h"

#include <atomic>

namespace pointdetail
{

namespace
{
std::atomic<std::size_t> ThreadCountOverride{ 0 };
}

std::size_t GetThreadCount()
{
  const std::size_t forced = ThreadCountOverride.load();
  if (forced > 0)
  {
    return forced;
  }
  const unsigned hardware = std::thread::hardware_concurrency();
  return hardware > 0 ? hardware : 1;
}

void SetThreadCount(std::size_t count)
{
  ThreadCountOverride.store(count);
}

} // namespace pointdetail
