// Scans at real size, through the VTK filters: a patch's selection from a 1M and a 20M-point
// cloud with the kept spatial index (and without, for comparison), a LAS read against the time
// its bytes take, and a 50M-point LAS end to end (read, select a 200k patch, parameterize, fit,
// extract, edit, map, write) with each stage's time and the peak memory per cloud point; a
// binary PLY read in bulk and by VTK's reader; each read also in five fresh processes (the
// program runs itself with `--read-once FILE`), as a user's first read, with its peak memory,
// and against a fresh block of the output's size written once (`--touch-once BYTES`: the memory
// the kernel must hand a first read, its floor).
//
//   build/bin/PointDetailScanBenchmarks                          # all of it (the 50M run: ~3 min)
//   build/bin/PointDetailScanBenchmarks --benchmark_filter=Select
//
// The LAS files go to $TMPDIR (1.7 GB for 50M points) and are removed at the end.
#include "LargeBuffer.h"
#include "Parallel.h"
#include "ScanFile.h"
#include "vtkGeometricDetailExtraction.h"
#include "vtkGeometricDetailMapping.h"
#include "vtkMeshlessParameterization.h"
#include "vtkMultilevelBSplineSurface.h"
#include "vtkPointDetailArrays.h"
#include "vtkPointPatchSelection.h"
#include "vtkScanReader.h"
#include "vtkScanWriter.h"

#include <benchmark/benchmark.h>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <vector>

namespace
{
using namespace pointdetail;

double PeakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// A terrain tile of `n` points, 1 km across, far from the origin (as UTM coordinates are), with
// the fields of LAS point format 3.
scan::PointTable Terrain(std::size_t n)
{
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  scan::PointTable table;
  table.Positions.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double u = unit(random), v = unit(random);
    table.Positions[i] = Vector3(500000.0 + 1000.0 * u, 4100000.0 + 1000.0 * v,
      100.0 + 20.0 * std::sin(6.0 * u) * std::cos(5.0 * v) +
        0.5 * std::sin(80.0 * u) * std::sin(70.0 * v));
  }
  scan::PointColumn& intensity = table.AddColumn("Intensity", scan::ValueType::UInt16);
  scan::PointColumn& classes = table.AddColumn("Classification", scan::ValueType::UInt8);
  scan::PointColumn& time = table.AddColumn("GPSTime", scan::ValueType::Float64);
  scan::PointColumn& colors = table.AddColumn("Colors", scan::ValueType::UInt8, 3);
  for (std::size_t i = 0; i < n; ++i)
  {
    intensity.Values<std::uint16_t>()[i] = static_cast<std::uint16_t>(i % 4096);
    classes.Values<std::uint8_t>()[i] = static_cast<std::uint8_t>(2 + i % 5);
    time.Values<double>()[i] = 3e8 + 1e-5 * static_cast<double>(i);
    for (int c = 0; c < 3; ++c)
      colors.Values<std::uint8_t>()[3 * i + c] = static_cast<std::uint8_t>((i >> (4 * c)) & 255);
  }
  return table;
}

std::string TemporaryLas(std::size_t n)
{
  static std::map<std::size_t, std::string> written;
  std::string& path = written[n];
  if (path.empty())
  {
    path =
      (std::filesystem::temp_directory_path() / ("pointdetail-bench-" + std::to_string(n) + ".las"))
        .string();
    scan::LasWriteOptions options;
    options.PointFormat = 3;
    options.Resolution = 0.001;
    scan::WriteLas(Terrain(n), path, options);
  }
  return path;
}

vtkSmartPointer<vtkPolyData> ReadScan(const std::string& path)
{
  vtkNew<vtkScanReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->ShallowCopy(reader->GetOutput());
  return data;
}

// The radius of a disk of about `points` points on the terrain of `n` (1 km square)
double RadiusFor(std::size_t points, std::size_t n)
{
  return 1000.0 * std::sqrt(static_cast<double>(points) / (M_PI * static_cast<double>(n)));
}

// The time the file's bytes take to read (the last of three reads: from the page cache)
double SecondsToReadBytes(const std::string& path)
{
  std::vector<char> bytes(std::filesystem::file_size(path));
  double seconds = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const auto start = std::chrono::steady_clock::now();
    std::FILE* file = std::fopen(path.c_str(), "rb");
    benchmark::DoNotOptimize(std::fread(bytes.data(), 1, bytes.size(), file));
    std::fclose(file);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return seconds;
}

// `--read-once PATH`: this program reads the scan PATH and prints the seconds and its peak
// memory in megabytes (a fresh process, as a user's first read)
int ReadOnce(const char* path)
{
  const auto start = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkPolyData> cloud = ReadScan(path);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%.6f %.3f %lld %lld\n", seconds, PeakMegabytes(),
    static_cast<long long>(cloud->GetNumberOfPoints()),
    static_cast<long long>(cloud->GetActualMemorySize()) * 1024);
  return cloud->GetNumberOfPoints() > 0 ? 0 : 1;
}

// `--touch-once BYTES`: the seconds a fresh block of BYTES takes to be written once on every
// thread (as the readers write their output: uninitialized, huge pages), in a fresh process: the
// floor under a first read, what the kernel takes to clear the pages the output needs
int TouchOnce(long long bytes)
{
  const auto start = std::chrono::steady_clock::now();
  LargeBuffer<std::uint8_t> block(static_cast<std::size_t>(bytes));
  ParallelFor(
    0, block.size(),
    [&](std::size_t begin, std::size_t end) { std::memset(block.data() + begin, 1, end - begin); },
    std::size_t(1) << 22);
  benchmark::ClobberMemory();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t sum = 0; // (read back: the writes are not dead)
  for (std::size_t i = 0; i < block.size(); i += 4096)
    sum += block[i];
  std::printf("%.6f %zu\n", seconds, sum);
  return 0;
}

// The median of five fresh processes' runs of this program with `arguments`, each printing
// its figures on one line (read by `scan`, false when it does not match)
template <typename Scan>
std::vector<double> FreshRuns(const std::string& arguments, Scan&& scan)
{
  std::vector<double> seconds;
  for (int k = 0; k < 5; ++k)
  {
    const std::string command =
      "'" + std::filesystem::read_symlink("/proc/self/exe").string() + "' " + arguments;
    std::FILE* child = popen(command.c_str(), "r");
    double s = 0.0;
    const bool read = child && scan(child, s);
    if (!child || pclose(child) != 0 || !read)
      return {};
    seconds.push_back(s);
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds;
}

// The median seconds and the peak bytes a point of five fresh processes reading `path`, and
// the median of five writing a fresh block of the output's size once (the floor)
void ReportFreshProcesses(benchmark::State& state, const std::string& path)
{
  double peak = 0.0, points = 1.0;
  long long output = 0;
  const auto reads = FreshRuns("--read-once '" + path + "'", [&](std::FILE* child, double& s) {
    double megabytes = 0.0;
    long long n = 0;
    if (std::fscanf(child, "%lf %lf %lld %lld", &s, &megabytes, &n, &output) != 4)
      return false;
    peak = std::max(peak, megabytes);
    points = static_cast<double>(n);
    return true;
  });
  const auto touches = FreshRuns("--touch-once " + std::to_string(output),
    [](std::FILE* child, double& s) { return std::fscanf(child, "%lf", &s) == 1; });
  if (reads.empty() || touches.empty())
  {
    state.SkipWithError("the fresh process did not read the file");
    return;
  }
  state.counters["fresh process s"] = reads[2];
  state.counters["fresh peak B/point"] = peak * 1048576.0 / points;
  state.counters["fresh output MB"] = static_cast<double>(output) / 1e6;
  state.counters["fresh output touched s"] = touches[2];
}

void ReportAgainstBytes(benchmark::State& state, const std::string& path, double raw, double total)
{
  state.counters["file MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  state.counters["bytes read s"] = raw;
  state.counters["times the bytes"] = total / static_cast<double>(state.iterations()) / raw;
}

void SelectFromCloud(benchmark::State& state)
{
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const bool keep = state.range(1) != 0;
  static std::map<std::size_t, vtkSmartPointer<vtkPolyData>> clouds;
  if (!clouds[n])
  {
    clouds[n] = ReadScan(TemporaryLas(n));
  }
  vtkNew<vtkPointPatchSelection> selection;
  selection->SetInputData(clouds[n]);
  selection->SetKeepSpatialIndex(keep);
  selection->SetRadius(RadiusFor(20000, n));
  selection->SetSeedPoint(500500.0, 4100500.0, 100.0);
  const auto first = std::chrono::steady_clock::now();
  selection->Update(); // (with the index: builds it)
  state.counters["first update s"] =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - first).count();
  int k = 0;
  for (auto _ : state)
  {
    // a new seed each time, as a user clicks round the cloud
    selection->SetSeedPoint(500300.0 + 100.0 * (k % 5), 4100300.0 + 90.0 * (k % 4), 100.0);
    ++k;
    selection->Update();
    if (selection->GetOutput()->GetNumberOfPoints() == 0)
    {
      state.SkipWithError("the selection failed");
    }
  }
  state.counters["patch points"] = static_cast<double>(selection->GetOutput()->GetNumberOfPoints());
}

// Reading a LAS file against reading its bytes (from the page cache both times)
void ReadLasFile(benchmark::State& state)
{
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const std::string path = TemporaryLas(n);
  const double raw = SecondsToReadBytes(path);
  double total = 0.0;
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(ReadScan(path));
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  ReportAgainstBytes(state, path, raw, total);
  ReportFreshProcesses(state, path);
}

// A binary PLY of `n` float points (x y z only, as a scanner's export): 12 bytes a point
std::string TemporaryPly(std::size_t n)
{
  const std::string path =
    (std::filesystem::temp_directory_path() / ("pointdetail-bench-" + std::to_string(n) + ".ply"))
      .string();
  if (!std::filesystem::exists(path))
  {
    const scan::PointTable terrain = Terrain(n);
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << n
        << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    std::vector<float> block;
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
        block.push_back(static_cast<float>(terrain.Positions[i][c] -
          (c == 0      ? 500000.0
              : c == 1 ? 4100000.0
                       : 0.0)));
      if (block.size() >= (1u << 20) || i + 1 == n)
      {
        out.write(reinterpret_cast<const char*>(block.data()),
          static_cast<std::streamsize>(block.size() * sizeof(float)));
        block.clear();
      }
    }
  }
  return path;
}

// Reading a binary PLY in bulk (vtkScanReader) and through VTK's own reader, against its bytes
void ReadPlyFile(benchmark::State& state)
{
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const bool vtk = state.range(1) != 0;
  const std::string path = TemporaryPly(n);
  const double raw = SecondsToReadBytes(path);
  double total = 0.0;
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    if (vtk)
    {
      vtkNew<vtkPLYReader> reader;
      reader->SetFileName(path.c_str());
      reader->Update();
      benchmark::DoNotOptimize(reader->GetOutput()->GetNumberOfPoints());
    }
    else
    {
      benchmark::DoNotOptimize(ReadScan(path));
    }
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  ReportAgainstBytes(state, path, raw, total);
  if (!vtk)
  {
    ReportFreshProcesses(state, path);
  }
}

// A 50M-point LAS end to end, once, each stage timed
void LasPipeline(benchmark::State& state)
{
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const std::string path = TemporaryLas(n);
  const std::string output = path + ".edited.las";
  const double before = PeakMegabytes();
  for (auto _ : state)
  {
    auto clock = std::chrono::steady_clock::now();
    const auto lap = [&](const char* name) {
      const auto now = std::chrono::steady_clock::now();
      state.counters[std::string(name) + " s"] = std::chrono::duration<double>(now - clock).count();
      clock = now;
    };
    vtkSmartPointer<vtkPolyData> cloud = ReadScan(path);
    lap("read");
    state.counters["read peak B/point"] =
      (PeakMegabytes() - before) * 1048576.0 / static_cast<double>(n);
    vtkNew<vtkPointPatchSelection> selection;
    selection->SetInputData(cloud);
    selection->SetSeedPoint(500500.0, 4100500.0, 100.0);
    selection->SetRadius(RadiusFor(200000, n));
    selection->Update();
    lap("select");
    vtkNew<vtkMeshlessParameterization> parameterization;
    parameterization->SetInputConnection(selection->GetOutputPort());
    parameterization->Update();
    lap("parameterize");
    vtkNew<vtkMultilevelBSplineSurface> fit;
    fit->SetInputConnection(parameterization->GetOutputPort());
    fit->SetNumberOfLevels(7);
    fit->Update();
    lap("fit");
    vtkNew<vtkGeometricDetailExtraction> extraction;
    extraction->SetInputConnection(parameterization->GetOutputPort());
    extraction->SetLatticeConnection(fit->GetOutputPort(0));
    extraction->Update();
    lap("extract");
    vtkNew<vtkPolyData> edited; // the middle third of the lattice lifted by 2 m
    edited->DeepCopy(fit->GetOutput(0));
    vtkPoints* control = edited->GetPoints();
    for (vtkIdType c = control->GetNumberOfPoints() / 3; c < 2 * control->GetNumberOfPoints() / 3;
         ++c)
    {
      double p[3];
      control->GetPoint(c, p);
      control->SetPoint(c, p[0], p[1], p[2] + 2.0);
    }
    lap("edit");
    vtkNew<vtkGeometricDetailMapping> mapping;
    mapping->SetInputConnection(extraction->GetOutputPort());
    mapping->SetLatticeData(edited);
    mapping->Update();
    lap("map");
    // the patch back into the cloud, by the ids the selection gave it
    vtkPolyData* mapped = mapping->GetOutput();
    auto* ids = vtkIdTypeArray::SafeDownCast(
      mapped->GetPointData()->GetArray(vtkPointDetailArrays::OriginalIdsName()));
    vtkPoints* points = cloud->GetPoints();
    for (vtkIdType i = 0; ids && i < mapped->GetNumberOfPoints(); ++i)
    {
      points->SetPoint(ids->GetValue(i), mapped->GetPoint(i));
    }
    points->Modified();
    vtkNew<vtkScanWriter> writer;
    writer->SetInputData(cloud);
    writer->SetFileName(output.c_str());
    writer->Write();
    lap("write");
    state.counters["patch points"] =
      static_cast<double>(selection->GetOutput()->GetNumberOfPoints());
    state.counters["cloud B/point"] =
      static_cast<double>(cloud->GetActualMemorySize()) * 1024.0 / static_cast<double>(n);
  }
  state.counters["peak B/point"] = (PeakMegabytes() - before) * 1048576.0 / static_cast<double>(n);
  std::filesystem::remove(output);
}

} // namespace

BENCHMARK(SelectFromCloud)
  ->Args({ 1000000, 1 })
  ->Args({ 20000000, 1 })
  ->Args({ 1000000, 0 })
  ->Args({ 20000000, 0 })
  ->Unit(benchmark::kMillisecond)
  ->Iterations(5);
BENCHMARK(ReadLasFile)->Arg(20000000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(ReadPlyFile)
  ->Args({ 20000000, 0 })
  ->Args({ 20000000, 1 })
  ->Unit(benchmark::kMillisecond)
  ->Iterations(2);
BENCHMARK(LasPipeline)->Arg(50000000)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

int main(int argc, char** argv)
{
  if (argc == 3 && std::string(argv[1]) == "--read-once")
  {
    return ReadOnce(argv[2]);
  }
  if (argc == 3 && std::string(argv[1]) == "--touch-once")
  {
    return TouchOnce(std::atoll(argv[2]));
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (const auto& entry :
    std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
  {
    if (entry.path().filename().string().rfind("pointdetail-bench-", 0) == 0)
    {
      std::filesystem::remove(entry.path());
    }
  }
  return 0;
}
