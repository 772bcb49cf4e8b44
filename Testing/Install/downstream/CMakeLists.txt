# A project built on the installed PointDetail, as a user's would be: find_package and one
# target to link. Testing/Install/test-downstream.sh configures, builds and runs it.
cmake_minimum_required(VERSION 3.16)
project(PointDetailDownstream LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(PointDetail 0.1 REQUIRED)
add_executable(downstream main.cxx)
target_link_libraries(downstream PRIVATE PointDetail::Filters)
