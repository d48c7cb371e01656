# A program of someone else's that uses the installed pillowref library:
# configured against the install tree by tests/install/install_test.sh.
cmake_minimum_required(VERSION 3.25)
project(pillowref_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(pillowref CONFIG REQUIRED)
add_executable(refine_a_box refine_a_box.cpp)
target_link_libraries(refine_a_box PRIVATE pillowref::check)
