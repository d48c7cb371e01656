cmake_minimum_required(VERSION 3.25)
project(pillowref VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PILLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PILLOW_FUZZ "Build only the libFuzzer harnesses of tests/fuzz (clang; scripts/fuzz.sh)" OFF)
if(PILLOW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PILLOW_FUZZ needs clang (CXX=clang++), found ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PILLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)

# Exodus II output is optional: Debian's libexodusii-dev (exodusII.h, libexoIIv2c, on netCDF).
find_path(EXODUS_INCLUDE_DIR exodusII.h)
find_library(EXODUS_LIBRARY NAMES exoIIv2c exodus)
find_library(NETCDF_LIBRARY NAMES netcdf)
if(EXODUS_INCLUDE_DIR AND EXODUS_LIBRARY AND NETCDF_LIBRARY)
  set(PILLOW_EXODUS ON)
  message(STATUS "pillowref: Exodus II output enabled (${EXODUS_LIBRARY})")
else()
  set(PILLOW_EXODUS OFF)
  message(STATUS "pillowref: Exodus II output DISABLED: exodusII.h or libexoIIv2c/libnetcdf not found (apt install libexodusii-dev)")
endif()

# The dimension-generic kernel (header-only, templated on D).
add_library(pillow_kernel INTERFACE)
target_include_directories(pillow_kernel INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pillow_kernel INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_options(pillow_kernel INTERFACE -Wall -Wextra)

# Files: whole-or-absent outputs, and the Exodus II writer or its stand-in
# that says the build lacks it.
if(PILLOW_EXODUS)
  add_library(pillow_io STATIC common/io/output_file.cpp common/io/exodus_writer.cpp)
  target_include_directories(pillow_io PRIVATE ${EXODUS_INCLUDE_DIR})
  target_link_libraries(pillow_io PUBLIC pillow_kernel PRIVATE ${EXODUS_LIBRARY} ${NETCDF_LIBRARY})
else()
  add_library(pillow_io STATIC common/io/output_file.cpp common/io/exodus_unavailable.cpp)
  target_link_libraries(pillow_io PUBLIC pillow_kernel)
endif()

# The command line's own code.
add_library(pillow_app STATIC common/app/memory_budget.cpp common/app/demo_command.cpp)
target_link_libraries(pillow_app PUBLIC pillow_kernel pillow_io)

if(PILLOW_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

# The quad and hex front ends.
add_library(pillow_front_ends STATIC
  src2d/front_end_2d.cpp
  src2d/demo2d.cpp
  src3d/front_end_3d.cpp
  src3d/table_3_1.cpp
  src3d/render_command.cpp)
target_link_libraries(pillow_front_ends PUBLIC pillow_kernel pillow_io pillow_app)

add_executable(pillowref common/app/main.cpp)
set(PILLOW_BUILD_DESCRIPTION "${CMAKE_BUILD_TYPE}")
if(PILLOW_SANITIZE)
  string(APPEND PILLOW_BUILD_DESCRIPTION ", sanitize=address,undefined")
endif()
target_compile_definitions(pillowref PRIVATE PILLOW_VERSION="${PROJECT_VERSION}" PILLOW_BUILD="${PILLOW_BUILD_DESCRIPTION}")
target_link_libraries(pillowref PRIVATE pillow_front_ends CLI11::CLI11)

option(PILLOW_BENCHMARKS "Build the benchmarks (bench/, Google Benchmark)" ON)
if(PILLOW_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
