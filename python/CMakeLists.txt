# The Python module `pillowref` (issue 13), with Debian's pybind11-dev for
# Debian's /usr/bin/python3 (the pyenv python3 on PATH has no numpy or
# meshio of Debian's). Built into build/python/; the tests of label python
# run it from there.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3)
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
  message(STATUS "pillowref: Python module DISABLED: pybind11 not found (apt install pybind11-dev python3-dev)")
  return()
endif()
pybind11_add_module(pillowref_python NO_EXTRAS pillowref_module.cpp)
set_target_properties(pillowref_python PROPERTIES OUTPUT_NAME pillowref LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_options(pillowref_python PRIVATE -Wall -Wextra -O1)  # bindings only; the work is in the layers
pillow_use_front_ends(pillowref_python)
set(PILLOW_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
