#pragma once
/// @file vtk_legacy_reader.hpp
/// Reading legacy VTK files ("simple legacy format", VTK User's Guide, "VTK
/// File Formats"): DATASET UNSTRUCTURED_GRID, ASCII or BINARY (binary data
/// big-endian, each block followed by a newline), the cell layout of
/// versions up to 4.2 (CELLS n size: a count before each cell's ids) and of
/// version 5.1 (CELLS with OFFSETS and CONNECTIVITY arrays), SCALARS and
/// FIELD cell arrays with one component, and the METADATA blocks VTK 9
/// writes. Errors name the file and the line (ASCII) or section (binary).

#include <string>
#include "read_mesh.hpp"

namespace pillow::io {

/// Read a legacy VTK unstructured grid of quads or hexes.
/// @throws std::runtime_error with a one-line message naming the file.
ReadMesh read_legacy_vtk(const std::string& file, const std::string& text);

}  // namespace pillow::io
