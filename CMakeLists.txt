cmake_minimum_required(VERSION 3.25)
project(pillowref VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PILLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PILLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The dimension-generic kernel (header-only, templated on D).
add_library(pillow_kernel INTERFACE)
target_include_directories(pillow_kernel INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pillow_kernel INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(pillow_kernel INTERFACE -Wall -Wextra)

# The quad and hex front ends.
add_library(pillow_front_ends STATIC
  src2d/front_end_2d.cpp
  src2d/demo2d.cpp
  src3d/front_end_3d.cpp
  src3d/table_3_1.cpp)
target_link_libraries(pillow_front_ends PUBLIC pillow_kernel)

add_executable(pillowref common/app/main.cpp)
target_link_libraries(pillowref PRIVATE pillow_front_ends CLI11::CLI11)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
