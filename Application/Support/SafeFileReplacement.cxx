// PointDetail application support: replacing a file safely (ReplaceFileSafely, declared in
// PointSetIO.h): the new contents go to a temporary file beside it, which is flushed to disk and
// renamed over it only once complete, so that a failure never destroys an existing file.
#include "PointSetIO.h"

#include "FileNames.h"
#include "TextParsing.h"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <exception>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pointdetail::io
{

using detail::Extension;
using detail::FileName;
using detail::SystemError;
using detail::ToLower;

namespace
{

// Creates a new empty file in `directory` to be renamed over `target` once written: hidden, unique
// to this process, and ending in the target's extension in lower case (vtkPLYWriter appends ".ply"
// to a name that does not end in ".ply"). Messages name `path`, the file the caller means.
bool CreateTemporaryFile(const std::string& directory, const std::string& target,
  const std::string& path, std::string& temporaryPath, std::string& error)
{
  const std::string name = FileName(target);
  static std::atomic<unsigned> counter{ 0 };
  for (int attempt = 0;; ++attempt)
  {
    temporaryPath = directory + "/." + name + ".tmp-" + std::to_string(getpid()) + "-" +
      std::to_string(counter++) + ToLower(Extension(target));
    const int fd = open(temporaryPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0)
    {
      close(fd);
      return true;
    }
    if (errno != EEXIST || attempt >= 100)
    {
      error = path + ": cannot create a temporary file in '" + directory + "': " + SystemError();
      return false;
    }
  }
}

} // namespace

bool ReplaceFileSafely(const std::string& path,
  const std::function<bool(const std::string& temporaryPath, std::string& error)>& writeTemporary,
  std::string& error)
{
  error.clear();
  if (path.empty())
  {
    error = "no file name given";
    return false;
  }
  // replace the file a symbolic link points to, not the link
  std::string target = path;
  struct stat info;
  if (lstat(path.c_str(), &info) == 0 && S_ISLNK(info.st_mode))
  {
    if (char* resolved = realpath(path.c_str(), nullptr))
    {
      target = resolved;
      std::free(resolved);
    }
  }
  bool exists = false;
  mode_t mode = 0;
  if (stat(target.c_str(), &info) == 0)
  {
    if (!S_ISREG(info.st_mode))
    {
      error = path + ": exists and is not a regular file; not replaced";
      return false;
    }
    exists = true;
    mode = info.st_mode & 07777;
  }

  const auto slash = target.find_last_of('/');
  const std::string directory =
    slash == std::string::npos ? "." : (slash == 0 ? "/" : target.substr(0, slash));
  std::string temporaryPath;
  if (!CreateTemporaryFile(directory, target, path, temporaryPath, error))
  {
    return false;
  }
  if (exists)
  {
    chmod(temporaryPath.c_str(), mode); // best effort: a failure only changes the permissions
  }

  std::string writeError;
  bool ok = false;
  try
  {
    ok = writeTemporary(temporaryPath, writeError);
  }
  catch (const std::exception& exception)
  {
    writeError = std::string("cannot write '") + path + "': " + exception.what();
  }
  if (!ok)
  {
    unlink(temporaryPath.c_str());
    error = writeError.empty() ? "cannot write '" + path + "'" : writeError;
    return false;
  }
  // on disk before the rename, so that a crash leaves the old file or the complete new one
  const int fd = open(temporaryPath.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || fsync(fd) != 0)
  {
    error = "cannot write '" + path + "': " + SystemError();
    if (fd >= 0)
    {
      close(fd);
    }
    unlink(temporaryPath.c_str());
    return false;
  }
  close(fd);
  if (rename(temporaryPath.c_str(), target.c_str()) != 0)
  {
    error = "cannot replace '" + path + "': " + SystemError();
    unlink(temporaryPath.c_str());
    return false;
  }
  const int directoryFd = open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (directoryFd >= 0)
  {
    fsync(directoryFd); // best effort: makes the rename itself durable
    close(directoryFd);
  }
  return true;
}

} // namespace pointdetail::io
