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
#include <limits>
#include <new>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace pointdetail
{

namespace detail
{
/// A block of at least `bytes` (at least `count` elements of `size` bytes: throws bad_alloc when
/// that overflows), to be freed with std::free; a big one on huge pages where the kernel gives
/// them on request (Linux's "madvise" mode): 2 MiB a fault instead of 4 KiB.
void* AllocateLarge(std::size_t count, std::size_t size);
/// `block` (of AllocateLarge or malloc) cut down to `bytes`, or `block` itself when it cannot be.
void* ShrinkLarge(void* block, std::size_t bytes);
} // namespace detail

/// A contiguous array of `T` that grows without initializing. (`T` is a plain value: the buffer
/// moves it with memcpy and never destroys it. Eigen's fixed-size vectors qualify in practice,
/// though their copy constructor is not trivial in the standard's sense.)
template <typename T>
class LargeBuffer
{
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

  /// Sets the size; the elements past the old size are uninitialized. (Growing doubles the room,
  /// so that a reader growing a row at a time stays linear.)
  void resize(std::size_t size)
  {
    this->Grow(size);
    this->Size = size;
  }
  /// Sets the size; the elements past the old size are `value`.
  void resize(std::size_t size, const T& value)
  {
    const T copy = value; // (it may be one of this buffer's own)
    const std::size_t old = this->Size;
    this->resize(size);
    std::fill(this->Data + std::min(old, size), this->Data + size, copy);
  }
  void assign(std::size_t size, const T& value)
  {
    const T copy = value;
    this->Size = 0;
    this->resize(size, copy);
  }
  template <typename Iterator>
  void assign(Iterator first, Iterator last)
  {
    LargeBuffer values; // (the range may be this buffer's own)
    values.insert(values.end(), first, last);
    this->swap(values);
  }
  /// Appends [first, last): `at` must be end() (a LargeBuffer only grows at its end).
  template <typename Iterator>
  void insert(T* at, Iterator first, Iterator last)
  {
    if (at != this->end())
    {
      throw std::invalid_argument("a LargeBuffer inserts at its end only");
    }
    const std::size_t count = static_cast<std::size_t>(std::distance(first, last));
    if (this->Size + count <= this->Capacity)
    {
      std::copy(first, last, this->Data + this->Size);
      this->Size += count;
      return;
    }
    // into a new block before the old one goes (the range may lie in it)
    LargeBuffer grown;
    grown.Reserve(std::max(this->Size + count, 2 * this->Capacity));
    if (this->Size > 0)
    {
      std::memcpy(static_cast<void*>(grown.Data), this->Data, this->Size * sizeof(T));
    }
    std::copy(first, last, grown.Data + this->Size);
    grown.Size = this->Size + count;
    this->swap(grown);
  }
  template <typename... Arguments>
  T& emplace_back(Arguments&&... arguments)
  {
    const T value(std::forward<Arguments>(arguments)...); // (before growing: they may be ours)
    this->Grow(this->Size + 1);
    T* at = new (this->Data + this->Size) T(value);
    ++this->Size;
    return *at;
  }
  void push_back(const T& value) { this->emplace_back(value); }
  /// Room for `capacity` values without growing again (uninitialized, as always).
  void reserve(std::size_t capacity) { this->Reserve(capacity); }
  void clear() { this->Size = 0; }

  /// Gives up the block, cut down to the elements held (to be freed with std::free), and leaves
  /// the buffer empty.
  T* Release()
  {
    T* block = this->Data;
    if (block && this->Capacity > this->Size)
    {
      block = static_cast<T*>(detail::ShrinkLarge(block, this->Size * sizeof(T)));
    }
    this->Data = nullptr;
    this->Size = this->Capacity = 0;
    return block;
  }

private:
  // room for `size` elements, doubling
  void Grow(std::size_t size)
  {
    if (size > this->Capacity)
    {
      const std::size_t doubled =
        this->Capacity > std::numeric_limits<std::size_t>::max() / 2 ? size : 2 * this->Capacity;
      this->Reserve(std::max(size, doubled));
    }
  }

  void Reserve(std::size_t capacity)
  {
    if (capacity <= this->Capacity)
    {
      return;
    }
    T* block = static_cast<T*>(detail::AllocateLarge(capacity, sizeof(T)));
    if (this->Size > 0)
    {
      std::memcpy(static_cast<void*>(block), this->Data, this->Size * sizeof(T));
    }
    std::free(this->Data);
    this->Data = block;
    this->Capacity = capacity;
  }

  T* Data = nullptr;
  std::size_t Size = 0;
  std::size_t Capacity = 0;
};

} // namespace pointdetail
