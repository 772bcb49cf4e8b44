// PointDetail core: storage for values by the million (a scan's positions and columns, a point
// grid's keys and order).
//
// A scan of 20M points holds a gigabyte of values. Three things make filling it slow that a
// std::vector cannot avoid: growing it writes zeros the filler overwrites at once, its memory
// cannot be handed to another owner (the VTK arrays had to copy every value), and a big block
// faults a page of 4 KiB at a time (on this kind of machine, clearing fresh pages is most of the
// cost). A LargeBuffer leaves new elements uninitialized, lets its block go (Release: the caller
// frees it with std::free, as VTK's VTK_DATA_ARRAY_FREE does), and asks the kernel for huge
// pages for a big block.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <new>
#include <type_traits>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace pointdetail
{

/// A contiguous array of `T` that grows without initializing.
template <typename T>
class LargeBuffer
{
  // (plain values: the buffer moves them with memcpy and never destroys them)
  static_assert(std::is_trivially_destructible_v<T>, "a LargeBuffer holds plain values");

public:
  LargeBuffer() = default;
  explicit LargeBuffer(std::size_t size) { this->resize(size); }
  template <typename Iterator, typename = decltype(*std::declval<Iterator>())>
  LargeBuffer(Iterator first, Iterator last)
  {
    this->assign(first, last);
  }
  LargeBuffer(std::initializer_list<T> values) { this->assign(values.begin(), values.end()); }
  LargeBuffer(const LargeBuffer& other) { this->assign(other.begin(), other.end()); }
  LargeBuffer(LargeBuffer&& other) noexcept { this->swap(other); }
  LargeBuffer& operator=(LargeBuffer other) noexcept
  {
    this->swap(other);
    return *this;
  }
  ~LargeBuffer() { std::free(this->Data); }

  void swap(LargeBuffer& other) noexcept
  {
    std::swap(this->Data, other.Data);
    std::swap(this->Size, other.Size);
    std::swap(this->Capacity, other.Capacity);
  }

  std::size_t size() const { return this->Size; }
  bool empty() const { return this->Size == 0; }
  T* data() { return this->Data; }
  const T* data() const { return this->Data; }
  T* begin() { return this->Data; }
  T* end() { return this->Data + this->Size; }
  const T* begin() const { return this->Data; }
  const T* end() const { return this->Data + this->Size; }
  T& operator[](std::size_t i) { return this->Data[i]; }
  const T& operator[](std::size_t i) const { return this->Data[i]; }
  T& front() { return this->Data[0]; }
  T& back() { return this->Data[this->Size - 1]; }
  const T& front() const { return this->Data[0]; }
  const T& back() const { return this->Data[this->Size - 1]; }

  /// Sets the size; the elements past the old size are uninitialized.
  void resize(std::size_t size)
  {
    this->Reserve(size);
    this->Size = size;
  }
  /// Sets the size; the elements past the old size are `value`.
  void resize(std::size_t size, const T& value)
  {
    const std::size_t old = this->Size;
    this->resize(size);
    std::fill(this->Data + std::min(old, size), this->Data + size, value);
  }
  void assign(std::size_t size, const T& value)
  {
    this->Size = 0;
    this->resize(size, value);
  }
  template <typename Iterator>
  void assign(Iterator first, Iterator last)
  {
    this->Size = 0;
    this->insert(this->end(), first, last);
  }
  /// Appends [first, last) (only at the end).
  template <typename Iterator>
  void insert(T* at, Iterator first, Iterator last)
  {
    const std::size_t offset = static_cast<std::size_t>(at - this->Data);
    const std::size_t count = static_cast<std::size_t>(std::distance(first, last));
    this->Grow(this->Size + count);
    std::copy(first, last, this->Data + offset);
    this->Size += count;
  }
  template <typename... Arguments>
  T& emplace_back(Arguments&&... arguments)
  {
    this->Grow(this->Size + 1);
    T* at = new (this->Data + this->Size) T(std::forward<Arguments>(arguments)...);
    ++this->Size;
    return *at;
  }
  void push_back(const T& value) { this->emplace_back(value); }
  void clear() { this->Size = 0; }

  /// Gives up the block (to be freed with std::free) and leaves the buffer empty.
  T* Release()
  {
    T* block = this->Data;
    this->Data = nullptr;
    this->Size = this->Capacity = 0;
    return block;
  }

private:
  // room for `size` elements, doubling (appends stay linear)
  void Grow(std::size_t size)
  {
    if (size > this->Capacity)
    {
      this->Reserve(std::max(size, 2 * this->Capacity));
    }
  }

  void Reserve(std::size_t capacity)
  {
    if (capacity <= this->Capacity)
    {
      return;
    }
    T* block = static_cast<T*>(Allocate(capacity * sizeof(T)));
    if (this->Size > 0)
    {
      std::memcpy(static_cast<void*>(block), this->Data, this->Size * sizeof(T));
    }
    std::free(this->Data);
    this->Data = block;
    this->Capacity = capacity;
  }

  // A block of at least `bytes`, freed with std::free; a big one on huge pages where the kernel
  // gives them on request (Linux's "madvise" mode): 2 MiB a fault instead of 4 KiB.
  static void* Allocate(std::size_t bytes)
  {
    constexpr std::size_t HugePage = std::size_t(2) << 20;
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
      block = std::malloc(std::max<std::size_t>(bytes, 1));
    }
    if (!block)
    {
      throw std::bad_alloc();
    }
    return block;
  }

  T* Data = nullptr;
  std::size_t Size = 0;
  std::size_t Capacity = 0;
};

} // namespace pointdetail
