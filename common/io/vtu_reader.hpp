#pragma once
/// @file vtu_reader.hpp
/// Reading VTK XML UnstructuredGrid files (.vtu; VTK User's Guide, "VTK File
/// Formats", XML formats): DataArrays in format "ascii", inline "binary"
/// (base64 of a size header and the data) and "appended" (raw or base64),
/// uncompressed or with vtkZLibDataCompressor (header: number of blocks,
/// block size, last block size, compressed sizes), header_type UInt32 or
/// UInt64, either byte order. Errors name the file and the array.

#include <cstdint>
#include <limits>
#include <string>
#include "read_mesh.hpp"

namespace pillow::io {

/// Read a VTK XML unstructured grid of quads or hexes (first Piece).
/// @param max_inflated  bytes that compressed arrays may inflate to, in all
/// @throws std::runtime_error with a one-line message naming the file.
ReadMesh read_vtu(const std::string& file, const std::string& text,
                  std::uint64_t max_inflated = std::numeric_limits<std::uint64_t>::max());

}  // namespace pillow::io
