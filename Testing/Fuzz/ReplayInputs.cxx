// The fuzz targets without libFuzzer: runs LLVMFuzzerTestOneInput once on each file named on
// the command line (a directory stands for the files in it), so that ctest replays the
// regression corpus with the ordinary build, and a crash found by fuzzing can be debugged.
#include "WholeFileReading.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace
{

// the files to replay, in the order of their paths (a run is the same on every machine)
std::set<std::filesystem::path> InputFiles(int argc, char** argv, bool& ok)
{
  std::set<std::filesystem::path> files;
  for (int a = 1; a < argc; ++a)
  {
    const std::filesystem::path path(argv[a]);
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
    {
      for (const auto& entry : std::filesystem::directory_iterator(path, error))
      {
        if (entry.is_regular_file())
        {
          files.insert(entry.path());
        }
      }
    }
    else if (std::filesystem::is_regular_file(path, error))
    {
      files.insert(path);
    }
    else
    {
      std::fprintf(stderr, "%s: no such file or directory\n", argv[a]);
      ok = false;
    }
  }
  return files;
}

} // namespace

int main(int argc, char** argv)
{
  bool ok = argc > 1;
  if (!ok)
  {
    std::fprintf(stderr, "usage: %s FILE_OR_DIRECTORY...\n", argv[0]);
    return 2;
  }
  const std::set<std::filesystem::path> files = InputFiles(argc, argv, ok);
  for (const std::filesystem::path& file : files)
  {
    std::string bytes;
    std::string error;
    if (!pointdetail::io::detail::ReadWholeFile(file.string(), bytes, error))
    {
      std::fprintf(stderr, "%s\n", error.c_str());
      ok = false;
      continue;
    }
    std::printf("%s (%zu bytes)\n", file.c_str(), bytes.size());
    std::fflush(stdout); // the last name printed is the input a crash came from
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%zu inputs replayed\n", files.size());
  return ok && !files.empty() ? 0 : 1;
}
