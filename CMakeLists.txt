cmake_minimum_required(VERSION 3.16)
# C as well as C++: ParaView is built with MPI and HDF5, whose find modules need C.
project(PointDetail VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POINTDETAIL_USE_PARAVIEW "Build against ParaView's VTK and build the ParaView plugin" ON)
option(POINTDETAIL_BUILD_TESTING "Build the tests" ON)
option(POINTDETAIL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(POINTDETAIL_BUILD_APPLICATIONS "Build the command-line tool and the editor" ON)
option(POINTDETAIL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POINTDETAIL_BUILD_FUZZERS "Build the readers' libFuzzer targets (clang; Testing/Fuzz)" OFF)

if(POINTDETAIL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(POINTDETAIL_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "POINTDETAIL_BUILD_FUZZERS needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  # our libraries are instrumented for coverage and checked by the sanitizers; VTK's (Debian's
  # ParaView build) are not: inside them the sanitizers see what they intercept (allocations,
  # memcpy) and the fuzzer finds its way by what our checks let through
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# installed programs and modules find our library and ParaView's VTK without LD_LIBRARY_PATH
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_FULL_LIBDIR}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter is the one that imports ParaView's vtkmodules (TOOLCHAIN.md)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter")
endif()

# One VTK for everything (see TOOLCHAIN.md): ParaView's when present, else a plain VTK.
set(_pointdetail_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMisc FiltersCore FiltersGeneral
  FiltersPoints IOCore IOLegacy IOPLY IOGeometry IOXML IOImage RenderingCore RenderingOpenGL2
  RenderingFreeType InteractionStyle InteractionWidgets GUISupportQt ParallelCore)
if(POINTDETAIL_USE_PARAVIEW)
  # ParaView's bundled FindMPI can break configuration when it runs first
  find_package(MPI QUIET COMPONENTS C)
  find_package(ParaView QUIET)
endif()
if(ParaView_FOUND)
  message(STATUS "PointDetail: building against ParaView ${ParaView_VERSION}'s VTK, with the plugin")
  set(POINTDETAIL_WITH_PARAVIEW ON)
else()
  find_package(VTK REQUIRED COMPONENTS ${_pointdetail_vtk_components} OPTIONAL_COMPONENTS Python WrappingPythonCore ParallelMPI)
  message(STATUS "PointDetail: building against VTK ${VTK_VERSION}, no ParaView plugin")
  set(POINTDETAIL_WITH_PARAVIEW OFF)
endif()

# ParaView's config dir ships a FindEigen3.cmake without the Eigen3::Eigen target
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)
find_package(Python3 COMPONENTS Interpreter Development)

# the module, its Python wrapping and the plugin must share one shared library
set(BUILD_SHARED_LIBS ON)

add_subdirectory(Filters/Core)

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES PointDetail::Filters
  PROVIDES_MODULES pointdetail_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${pointdetail_modules}
  INSTALL_EXPORT PointDetail
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/pointdetail"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/pointdetail"
  VERSION "${PROJECT_VERSION}")

# find_package(PointDetail) for projects built on it (Testing/Install/downstream is one)
include(CMakePackageConfigHelpers)
set(_pointdetail_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/pointdetail")
configure_package_config_file(Filters/PointDetailConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/PointDetailConfig.cmake" INSTALL_DESTINATION "${_pointdetail_cmake_dir}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/PointDetailConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/PointDetailConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/PointDetailConfigVersion.cmake" DESTINATION "${_pointdetail_cmake_dir}")

if(POINTDETAIL_WITH_PARAVIEW)
  # beside ParaView's own plugins; the Python package and the profile script point at it
  set(POINTDETAIL_PARAVIEW_LIBRARY_DIR "${ParaView_PREFIX_PATH}/${CMAKE_INSTALL_LIBDIR}")
  if(EXISTS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/${PARAVIEW_PLUGIN_SUBDIR}")
    set(POINTDETAIL_PARAVIEW_LIBRARY_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}")
  endif()
  set(POINTDETAIL_PARAVIEW_LIBRARY_DIR "${POINTDETAIL_PARAVIEW_LIBRARY_DIR}"
    CACHE PATH "The library directory of the ParaView the plugin is installed into")
  set(POINTDETAIL_PLUGIN_BUILD_DIR "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/${PARAVIEW_PLUGIN_SUBDIR}/PointDetail")
  set(POINTDETAIL_PLUGIN_INSTALL_DIR "${POINTDETAIL_PARAVIEW_LIBRARY_DIR}/${PARAVIEW_PLUGIN_SUBDIR}/PointDetail")
  set(POINTDETAIL_PLUGIN_BUILD_FILE "${POINTDETAIL_PLUGIN_BUILD_DIR}/PointDetail.so")
  set(POINTDETAIL_PLUGIN_INSTALL_FILE "${POINTDETAIL_PLUGIN_INSTALL_DIR}/PointDetail.so")
  add_subdirectory(Filters/ParaView)
endif()
add_subdirectory(Filters/Python)
add_subdirectory(Data)
if(POINTDETAIL_BUILD_APPLICATIONS OR POINTDETAIL_BUILD_TESTING OR POINTDETAIL_BUILD_FUZZERS)
  add_subdirectory(Application) # (its support library only, for the tests and fuzz targets)
endif()
if(POINTDETAIL_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
elseif(POINTDETAIL_BUILD_FUZZERS)
  add_subdirectory(Testing/Fuzz)
endif()
