cmake_minimum_required(VERSION 3.25)
project(pillowref VERSION 0.2 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static libraries also go into the Python module
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PILLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PILLOW_FUZZ "Build only the libFuzzer harnesses of tests/fuzz (clang; scripts/fuzz.sh)" OFF)
option(PILLOW_PYTHON "Build the Python module (pybind11, Debian's python3)" ON)
option(PILLOW_BENCHMARKS "Build the benchmarks (bench/, Google Benchmark)" ON)
if(PILLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PILLOW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PILLOW_FUZZ needs clang (CXX=clang++), found ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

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

# One static library per layer of common/ (README "Layers"), each linking only
# the layers below it; every template is compiled once per dimension, in the
# layer's <layer>2.cpp and <layer>3.cpp.
function(pillow_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(pillow_${name} STATIC ${L_SOURCES})
  add_library(pillowref::${name} ALIAS pillow_${name})
  set_target_properties(pillow_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME pillowref_${name})
  target_include_directories(pillow_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
  target_compile_options(pillow_${name} PRIVATE -Wall -Wextra)
  target_link_libraries(pillow_${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
endfunction()

pillow_layer(numerics SOURCES common/numerics/numerics2.cpp common/numerics/numerics3.cpp common/numerics/union_find.cpp common/numerics/conflict_order.cpp PUBLIC Eigen3::Eigen Threads::Threads)
if(PILLOW_SANITIZE)
  # Instrumented libraries need the sanitizer runtimes in whatever links
  # them, the installed package's consumers included.
  target_link_options(pillow_numerics INTERFACE -fsanitize=address,undefined)
endif()
# The headers every layer parses, precompiled once and shared by the layers'
# libraries (they are compiled with the same flags).
option(PILLOW_PRECOMPILED_HEADERS "Precompile the common headers (faster builds)" ON)
set(PILLOW_PCH_HEADERS <Eigen/Dense> <nlohmann/json.hpp> <algorithm> <array> <cmath> <cstdint> <limits> <map> <memory> <optional> <sstream> <stdexcept> <string> <vector>)
if(PILLOW_PRECOMPILED_HEADERS)
  target_precompile_headers(pillow_numerics PRIVATE ${PILLOW_PCH_HEADERS})
endif()
function(pillow_share_pch target)
  if(PILLOW_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} REUSE_FROM pillow_numerics)
  endif()
endfunction()
pillow_layer(kernel
  SOURCES common/kernel/kernel2.cpp common/kernel/kernel3.cpp common/kernel/slice_pair.cpp common/kernel/alternative.cpp common/kernel/domain_boundary.cpp
  PUBLIC pillow_numerics)
pillow_layer(quality
  SOURCES common/quality/quality2.cpp common/quality/quality3.cpp common/quality/metrics.cpp common/quality/quality_report.cpp
  PUBLIC pillow_kernel nlohmann_json::nlohmann_json)
pillow_layer(smooth SOURCES common/smooth/smooth2.cpp common/smooth/smooth3.cpp common/smooth/smooth_options.cpp PUBLIC pillow_quality)
if(PILLOW_EXODUS)
  set(PILLOW_EXODUS_SOURCE common/io/exodus_writer.cpp)
else()
  set(PILLOW_EXODUS_SOURCE common/io/exodus_unavailable.cpp)
endif()
pillow_layer(io
  SOURCES common/io/io2.cpp common/io/io3.cpp common/io/binary_data.cpp common/io/gmsh_reader.cpp common/io/mesh_reader.cpp
    common/io/mesh_writer.cpp common/io/output_file.cpp common/io/parse_number.cpp common/io/printable.cpp common/io/read_mesh.cpp
    common/io/svg.cpp common/io/text_file.cpp common/io/tokens.cpp common/io/vtk_legacy_reader.cpp common/io/vtk_types.cpp
    common/io/triangle_surface_reader.cpp common/io/vtu_reader.cpp ${PILLOW_EXODUS_SOURCE}
  PUBLIC pillow_smooth PRIVATE ZLIB::ZLIB)
if(PILLOW_EXODUS)
  target_include_directories(pillow_io PRIVATE ${EXODUS_INCLUDE_DIR})
  target_link_libraries(pillow_io PRIVATE ${EXODUS_LIBRARY} ${NETCDF_LIBRARY})
endif()
pillow_layer(geometry SOURCES common/geometry/solid.cpp common/geometry/triangle_solid.cpp PUBLIC pillow_io)
pillow_layer(check
  SOURCES common/check/check2.cpp common/check/check3.cpp common/check/report.cpp common/check/external/mesh_check_report.cpp common/check/external/refinement_diff_report.cpp common/check/external/check_refinement.cpp
  PUBLIC pillow_io)
pillow_layer(app
  SOURCES common/app/app2.cpp common/app/app3.cpp common/app/adapt_command.cpp common/app/check_command.cpp common/app/conformance_case_files.cpp common/app/conformance_cases.cpp common/app/demo_command.cpp common/app/diff_command.cpp common/app/input_mesh.cpp
    common/app/memory_budget.cpp common/app/nested_refine.cpp common/app/quality_command.cpp common/app/refine_command.cpp common/app/selection_spec.cpp common/app/suite_command.cpp common/app/summary.cpp
  PUBLIC pillow_check pillow_geometry)

foreach(layer kernel quality smooth io geometry check app)
  pillow_share_pch(pillow_${layer})
endforeach()
# Files that include little: loading the precompiled header (about 0.8 s)
# costs more than it saves (measured per file, README "Build time").
set_source_files_properties(common/numerics/union_find.cpp common/numerics/conflict_order.cpp common/kernel/alternative.cpp common/kernel/slice_pair.cpp
  common/io/parse_number.cpp common/io/printable.cpp common/io/binary_data.cpp common/io/vtk_types.cpp common/io/svg.cpp
  common/app/memory_budget.cpp src2d/step_page.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

# The dimension front ends: what the command line declares in
# common/app/front_ends.hpp and named_shapes.hpp. Object libraries, linked
# directly into every program that links the command line's layer
# (pillow_use_front_ends), so that no cycle of static libraries arises.
add_library(pillow_front_2d OBJECT src2d/front_end_2d.cpp src2d/adapted_grid_picture.cpp src2d/demo2d.cpp src2d/step_pictures.cpp src2d/step_page.cpp src2d/thesis_figures.cpp)
add_library(pillow_front_3d OBJECT src3d/front_end_3d.cpp src3d/table_3_1.cpp src3d/table_3_1_shapes.cpp src3d/table_4_1.cpp src3d/table_4_1_shapes.cpp src3d/cutaway.cpp src3d/render_command.cpp)
foreach(f pillow_front_2d pillow_front_3d)
  target_link_libraries(${f} PUBLIC pillow_app)
  target_compile_options(${f} PRIVATE -Wall -Wextra)
  pillow_share_pch(${f})
endforeach()
function(pillow_use_front_ends target)
  target_link_libraries(${target} PRIVATE pillow_front_2d pillow_front_3d pillow_app)
endfunction()

if(PILLOW_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_executable(pillowref common/app/main.cpp common/app/large_page_allocation.cpp)
# main.cpp is the command-line parsing (CLI11, 12 s of -O3); the work is in the layers.
target_compile_options(pillowref PRIVATE -O1)
set(PILLOW_BUILD_DESCRIPTION "${CMAKE_BUILD_TYPE}")
if(PILLOW_SANITIZE)
  string(APPEND PILLOW_BUILD_DESCRIPTION ", sanitize=address,undefined")
endif()
target_compile_definitions(pillowref PRIVATE PILLOW_VERSION="${PROJECT_VERSION}" PILLOW_BUILD="${PILLOW_BUILD_DESCRIPTION}")
target_compile_options(pillowref PRIVATE -Wall -Wextra)
target_link_libraries(pillowref PRIVATE CLI11::CLI11)
pillow_use_front_ends(pillowref)

# cmake --install: the headers of common/ as include/pillowref/<layer>/, the
# static libraries of the layers below the command line, and
# pillowrefConfig.cmake with the targets pillowref::numerics, ::kernel,
# ::quality, ::smooth, ::io, ::geometry, ::check (README "Using the library").
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY common/ DESTINATION include/pillowref FILES_MATCHING PATTERN "*.hpp" PATTERN "*.inl" PATTERN "app" EXCLUDE)
install(TARGETS pillow_numerics pillow_kernel pillow_quality pillow_smooth pillow_io pillow_geometry pillow_check EXPORT pillowrefTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS pillowref RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT pillowrefTargets NAMESPACE pillowref:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pillowref)
configure_package_config_file(cmake/pillowrefConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/pillowrefConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pillowref)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pillowrefConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pillowrefConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/pillowrefConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pillowref)

if(PILLOW_PYTHON)
  add_subdirectory(python)
endif()

if(PILLOW_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
