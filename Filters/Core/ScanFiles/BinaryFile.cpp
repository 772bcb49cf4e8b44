#include "BinaryFile.h"

#include "Error.h"

#include <cerrno>
#include <cstring>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace pointdetail::scan
{

namespace
{
std::string Reason()
{
  return std::strerror(errno);
}
} // namespace

InputFile::InputFile(const std::string& path)
  : FilePath(path)
{
  struct stat status;
  if (::stat(path.c_str(), &status) != 0)
  {
    throw Error("cannot open '" + path + "': " + Reason());
  }
  // a FIFO or a device would be read forever
  if (!S_ISREG(status.st_mode))
  {
    throw Error("cannot read '" + path + "': not a regular file");
  }
  this->Stream = std::fopen(path.c_str(), "rb");
  if (!this->Stream)
  {
    throw Error("cannot open '" + path + "': " + Reason());
  }
  this->FileSize = static_cast<std::uint64_t>(status.st_size);
}

InputFile::~InputFile()
{
  if (this->Stream)
  {
    std::fclose(this->Stream);
  }
}

void InputFile::ReadAt(std::uint64_t offset, void* into, std::size_t size, const char* what)
{
  if (offset > this->FileSize || size > this->FileSize - offset)
  {
    throw Error("'" + this->FilePath + "' is truncated: " + what + " needs bytes " +
      std::to_string(offset) + " to " + std::to_string(offset + size) + " of a file of " +
      std::to_string(this->FileSize));
  }
  if (size == 0)
  {
    return;
  }
  if (::fseeko(this->Stream, static_cast<off_t>(offset), SEEK_SET) != 0 ||
    std::fread(into, 1, size, this->Stream) != size)
  {
    throw Error("cannot read '" + this->FilePath + "': " + Reason());
  }
}

void InputFile::ReadAtConcurrently(
  std::uint64_t offset, void* into, std::size_t size, const char* what)
{
  if (offset > this->FileSize || size > this->FileSize - offset)
  {
    this->ReadAt(offset, nullptr, size, what); // throws the truncation message
  }
  auto* at = static_cast<std::uint8_t*>(into);
  while (size > 0)
  {
    const ssize_t read = ::pread(::fileno(this->Stream), at, size, static_cast<off_t>(offset));
    if (read < 0 && errno == EINTR)
      continue;
    if (read <= 0)
    {
      throw Error("cannot read '" + this->FilePath + "': " +
        (read == 0 ? std::string("it ended early (was it cut while being read?)") : Reason()));
    }
    at += read;
    offset += static_cast<std::uint64_t>(read);
    size -= static_cast<std::size_t>(read);
  }
}

std::vector<std::uint8_t> InputFile::BytesAt(
  std::uint64_t offset, std::size_t size, const char* what)
{
  if (offset > this->FileSize || size > this->FileSize - offset)
  {
    this->ReadAt(offset, nullptr, size, what); // throws the truncation message
  }
  std::vector<std::uint8_t> bytes(size);
  this->ReadAt(offset, bytes.data(), size, what);
  return bytes;
}

OutputFile::OutputFile(const std::string& path)
  : FilePath(path)
{
  std::random_device random;
  const std::string::size_type slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  this->TemporaryPath = folder + "." + name + "." + std::to_string(random()) + ".partial";
  this->Stream = std::fopen(this->TemporaryPath.c_str(), "wb");
  if (!this->Stream)
  {
    throw Error("cannot write '" + path + "': " + Reason());
  }
}

OutputFile::~OutputFile()
{
  if (this->Stream)
  {
    std::fclose(this->Stream);
    std::remove(this->TemporaryPath.c_str());
  }
}

void OutputFile::Fail(const char* doing)
{
  const std::string reason = Reason();
  std::fclose(this->Stream);
  this->Stream = nullptr;
  std::remove(this->TemporaryPath.c_str());
  throw Error(std::string("cannot ") + doing + " '" + this->FilePath + "': " + reason);
}

void OutputFile::Write(const void* bytes, std::size_t size)
{
  if (size > 0 && std::fwrite(bytes, 1, size, this->Stream) != size)
  {
    this->Fail("write");
  }
}

void OutputFile::WriteAt(std::uint64_t offset, const void* bytes, std::size_t size)
{
  if (::fseeko(this->Stream, static_cast<off_t>(offset), SEEK_SET) != 0 ||
    std::fwrite(bytes, 1, size, this->Stream) != size || ::fseeko(this->Stream, 0, SEEK_END) != 0)
  {
    this->Fail("write");
  }
}

void OutputFile::Commit()
{
  if (std::fflush(this->Stream) != 0 || ::fsync(::fileno(this->Stream)) != 0)
  {
    this->Fail("write");
  }
  if (std::fclose(this->Stream) != 0)
  {
    this->Stream = nullptr;
    std::remove(this->TemporaryPath.c_str());
    throw Error("cannot write '" + this->FilePath + "': " + Reason());
  }
  this->Stream = nullptr;
  if (std::rename(this->TemporaryPath.c_str(), this->FilePath.c_str()) != 0)
  {
    const std::string reason = Reason();
    std::remove(this->TemporaryPath.c_str());
    throw Error("cannot write '" + this->FilePath + "': " + reason);
  }
}

} // namespace pointdetail::scan
