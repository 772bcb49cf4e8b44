# Google Benchmark programs (built, not run by ctest): the stages on synthetic 100k and 1M
# point patches. Run them by hand, e.g. build/bin/PointDetailBenchmarks --benchmark_filter=1000000
find_package(benchmark REQUIRED)
add_executable(PointDetailBenchmarks BenchmarkStages.cpp)
target_link_libraries(PointDetailBenchmarks PRIVATE PointDetail::Core PointDetailTestingCommon benchmark::benchmark)

# scans at real size through the filters: selection from 20M points, LAS reading, a 50M-point
# LAS end to end (build/bin/PointDetailScanBenchmarks)
add_executable(PointDetailScanBenchmarks ScanBenchmark.cxx)
target_link_libraries(PointDetailScanBenchmarks PRIVATE PointDetail::Filters PointDetail::Core
  benchmark::benchmark VTK::CommonCore VTK::CommonDataModel VTK::IOPLY)

# the detail mapping through its filter against the core alone and the bytes it moves
# (build/bin/PointDetailFilterBenchmarks)
add_executable(PointDetailFilterBenchmarks FilterBenchmark.cxx)
target_link_libraries(PointDetailFilterBenchmarks PRIVATE PointDetail::Filters PointDetail::Core
  PointDetailTestingCommon benchmark::benchmark VTK::CommonCore VTK::CommonDataModel)

# a drag step against CGAL's as-rigid-as-possible deformation (Surface_mesh_deformation, header
# only: CGAL is a dependency already) on the same model (build/bin/PointDetailDeformationComparison)
add_executable(PointDetailDeformationComparison DeformationComparison.cxx)
target_link_libraries(PointDetailDeformationComparison PRIVATE PointDetail::Core
  PointDetailTestingCommon benchmark::benchmark CGAL::CGAL Eigen3::Eigen)
target_compile_definitions(PointDetailDeformationComparison PRIVATE CGAL_EIGEN3_ENABLED)

# the fit against ITK's multilevel B-spline filter, when ITK 5 is installed (an optional peer:
# apt install libinsighttoolkit5-dev; build/bin/PointDetailFitComparison)
find_package(ITK 5 QUIET COMPONENTS ITKCommon ITKImageGrid)
if(ITK_FOUND)
  add_executable(PointDetailFitComparison FitComparison.cxx)
  target_include_directories(PointDetailFitComparison SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
  target_link_libraries(PointDetailFitComparison PRIVATE PointDetail::Core PointDetailTestingCommon
    benchmark::benchmark ${ITK_LIBRARIES})
else()
  message(STATUS "ITK 5 not found: PointDetailFitComparison is not built")
endif()

add_executable(PointDetailMemoryReport MemoryReport.cxx)
target_link_libraries(PointDetailMemoryReport PRIVATE PointDetail::Filters PointDetail::Core
  PointDetailTestingCommon VTK::CommonCore VTK::CommonDataModel)

if(TARGET PointDetailEditor)
  add_executable(PointDetailEditorBenchmarks EditorBenchmark.cxx)
  target_link_libraries(PointDetailEditorBenchmarks PRIVATE PointDetailEditor PointDetailTestingCommon
    benchmark::benchmark)
  vtk_module_autoinit(TARGETS PointDetailEditorBenchmarks
    MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
endif()

# the pipeline on a 5M-point cloud split over MPI ranks: time per stage and peak memory per rank
# (mpirun --allow-run-as-root --oversubscribe -np 4 build/bin/PointDetailDistributedBenchmarks)
if(TARGET VTK::ParallelMPI)
  add_executable(PointDetailDistributedBenchmarks DistributedBenchmark.cxx)
  target_link_libraries(PointDetailDistributedBenchmarks PRIVATE PointDetail::Filters VTK::ParallelMPI
    VTK::ParallelCore VTK::CommonCore VTK::CommonDataModel benchmark::benchmark)
endif()
