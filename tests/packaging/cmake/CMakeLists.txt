# Consumer of the installed CMake package (tools/ci-packaging.sh):
#   cmake -S tests/packaging/cmake -B B -DCMAKE_PREFIX_PATH=<prefix>
#         [-DCCS_EXPECT_VERSION=x.y.z] [-DCCS_REQUIRE_CL=ON]
cmake_minimum_required(VERSION 3.13)
project(ccsmooth_cmake_consumer C)

# The version file must refuse an incompatible version.
find_package(ccsmooth 999 CONFIG QUIET)
if(ccsmooth_FOUND)
  message(FATAL_ERROR "find_package(ccsmooth 999) accepted version ${ccsmooth_VERSION}")
endif()

set(_components)
if(CCS_REQUIRE_CL)
  set(_components COMPONENTS ccsmooth_cl)
endif()
find_package(ccsmooth ${CCS_EXPECT_VERSION} CONFIG REQUIRED ${_components})
message(STATUS "ccsmooth ${ccsmooth_VERSION} from ${ccsmooth_DIR}")

set(src ${CMAKE_CURRENT_SOURCE_DIR}/../src)

add_executable(consumer ${src}/main.c)
target_link_libraries(consumer PRIVATE ccsmooth::ccsmooth)

add_executable(consumer_static ${src}/main.c)
target_link_libraries(consumer_static PRIVATE ccsmooth::ccsmooth_static)

if(TARGET ccsmooth::ccsmooth_cl)
  add_executable(consumer_cl ${src}/main_cl.c)
  target_link_libraries(consumer_cl PRIVATE ccsmooth::ccsmooth_cl)
endif()
