#include "Parallel.h"

#include <atomic>
#include <cstdlib>
#include <string>

namespace pointdetail
{

namespace
{
std::atomic<std::size_t> ThreadCountOverride{ 0 };

// a positive whole number, else 0
std::size_t Positive(const char* text)
{
  if (!text || !*text)
  {
    return 0;
  }
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return *end == '\0' && value > 0 ? static_cast<std::size_t>(value) : 0;
}
} // namespace

std::size_t DefaultThreadCount(
  const std::function<const char*(const char*)>& environment, std::size_t hardware)
{
  if (const std::size_t asked = Positive(environment("VTK_SMP_MAX_THREADS")))
  {
    return asked;
  }
  // the processes of an MPI run on this machine, as the launchers say (Open MPI, MPICH and
  // its derivatives, MVAPICH, Slurm)
  std::size_t local = 1;
  for (const char* name : { "OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS",
         "MV2_COMM_WORLD_LOCAL_SIZE", "SLURM_NTASKS_PER_NODE" })
  {
    if (const std::size_t ranks = Positive(environment(name)))
    {
      local = ranks;
      break;
    }
  }
  return std::max<std::size_t>(1, std::max<std::size_t>(1, hardware) / local);
}

std::size_t GetThreadCount()
{
  const std::size_t forced = ThreadCountOverride.load();
  if (forced > 0)
  {
    return forced;
  }
  // (the environment of a run does not change: read once)
  static const std::size_t byDefault = DefaultThreadCount(
    [](const char* name) { return std::getenv(name); }, std::thread::hardware_concurrency());
  return byDefault;
}

void SetThreadCount(std::size_t count)
{
  ThreadCountOverride.store(count);
}

} // namespace pointdetail
