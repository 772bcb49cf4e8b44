// PointDetail core: files read and written in large blocks, with messages that name them.
//
// The scan readers read records in chunks of about a megabyte, a chunk per thread at a time (a
// 50M-point LAS is not held twice in memory); the writers write to a temporary file beside the
// target that replaces it only once complete, so a failed write never destroys an existing file.
#pragma once

#include "Parallel.h"
#include "Progress.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace pointdetail::scan
{

/// A file opened for reading. Every failure throws Error naming the file.
class InputFile
{
public:
  explicit InputFile(const std::string& path);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::string& Path() const { return this->FilePath; }
  std::uint64_t Size() const { return this->FileSize; }

  /// Reads `size` bytes at `offset` into `into`; throws "'path' is truncated: `what` ..." when
  /// the file ends before.
  void ReadAt(std::uint64_t offset, void* into, std::size_t size, const char* what);
  /// As ReadAt, from several threads at once (each its own part of the file: pread, which does
  /// not move the stream ReadAt reads through).
  void ReadAtConcurrently(std::uint64_t offset, void* into, std::size_t size, const char* what);
  /// The `size` bytes at `offset`.
  std::vector<std::uint8_t> BytesAt(std::uint64_t offset, std::size_t size, const char* what);

private:
  std::string FilePath;
  std::FILE* Stream = nullptr;
  std::uint64_t FileSize = 0;
};

/// Reads `n` records of `size` bytes from `offset` on, in chunks of about a megabyte, each
/// thread reading (ReadAtConcurrently) and decoding chunks of its own: a chunk stays in the cache
/// from its copy out of the page cache to its decode, where a block of many megabytes sent both to
/// memory (two to four times as long). `decode(records, first, count)` gets the records of
/// `first` to `first + count`; `progress` (from 0 to 1) is reported from the calling thread.
template <typename Decode>
void ReadRecordsInChunks(InputFile& file, std::uint64_t offset, std::size_t n, std::size_t size,
  const char* what, Decode&& decode, const ProgressFunction& progress = {})
{
  const std::size_t chunk =
    std::max<std::size_t>(1, (std::size_t(1) << 20) / std::max<std::size_t>(size, 1));
  ParallelFor(
    0, (n + chunk - 1) / chunk,
    [&](std::size_t begin, std::size_t end) {
      std::vector<std::uint8_t> records(std::min(n, chunk) * size);
      for (std::size_t c = begin; c < end; ++c)
      {
        const std::size_t first = c * chunk, count = std::min(chunk, n - first);
        file.ReadAtConcurrently(offset + first * size, records.data(), count * size, what);
        decode(static_cast<const std::uint8_t*>(records.data()), first, count);
        if (progress && begin == 0) // (the calling thread's share, the first)
          progress(static_cast<double>(c + 1 - begin) / static_cast<double>(end - begin));
      }
    },
    1);
}

/// A file being written: a temporary file beside `path` until Commit renames it over `path`;
/// removed if never committed.
class OutputFile
{
public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& Path() const { return this->FilePath; }
  void Write(const void* bytes, std::size_t size);
  void Write(const std::string& text) { this->Write(text.data(), text.size()); }
  /// Writes `size` bytes at `offset` from the start (a header completed last).
  void WriteAt(std::uint64_t offset, const void* bytes, std::size_t size);
  /// Flushes, closes and renames the temporary file over the target.
  void Commit();

private:
  [[noreturn]] void Fail(const char* doing);
  std::string FilePath;
  std::string TemporaryPath;
  std::FILE* Stream = nullptr;
};

} // namespace pointdetail::scan
