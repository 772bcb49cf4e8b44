// PointDetail core: files read and written in large blocks, with messages that name them.
//
// The scan readers read records in blocks of a few megabytes (a 50M-point LAS is not held twice
// in memory); the writers write to a temporary file beside the target that replaces it only once
// complete, so a failed write never destroys an existing file.
#pragma once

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
