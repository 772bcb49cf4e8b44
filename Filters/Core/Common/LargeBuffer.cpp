#include "LargeBuffer.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace pointdetail::detail
{

void* AllocateLarge(std::size_t count, std::size_t size)
{
  constexpr std::size_t HugePage = std::size_t(2) << 20;
  if (size > 0 && count > (std::numeric_limits<std::size_t>::max() - HugePage) / size)
  {
    throw std::bad_alloc();
  }
  const std::size_t bytes = std::max<std::size_t>(count * size, 1);
  void* block = nullptr;
  if (bytes >= 4 * HugePage)
  {
    block = std::aligned_alloc(HugePage, (bytes + HugePage - 1) / HugePage * HugePage);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (block)
    {
      madvise(block, bytes, MADV_HUGEPAGE);
    }
#endif
  }
  else
  {
    block = std::malloc(bytes);
  }
  if (!block)
  {
    throw std::bad_alloc();
  }
  return block;
}

void* ShrinkLarge(void* block, std::size_t bytes)
{
  void* shrunk = std::realloc(block, std::max<std::size_t>(bytes, 1));
  return shrunk ? shrunk : block;
}

} // namespace pointdetail::detail
