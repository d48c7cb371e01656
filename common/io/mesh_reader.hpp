#pragma once
/// @file mesh_reader.hpp
/// Read a quad or hex mesh by its extension: .vtk (legacy VTK, ASCII or
/// binary), .vtu (VTK XML), .msh (Gmsh 4.1 or 2.2 ASCII).
///
/// The work is bounded before it starts (issue 12): only regular files are
/// read unless ReadOptions::allow_special_files says otherwise (a FIFO or a
/// device may never end); the first bytes must look like the format the
/// extension names before the rest is read; and a file larger than
/// ReadOptions::max_bytes is refused before it is read.

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "gmsh_reader.hpp"
#include "read_mesh.hpp"
#include "text_file.hpp"
#include "vtk_legacy_reader.hpp"
#include "vtu_reader.hpp"

namespace pillow::io {

bool has_extension(const std::string& path, const std::string& ext);

/// The mesh formats read, by extension.
enum class InputFormat { LegacyVtk, Vtu, Gmsh };

/// Whether the first bytes of a file (`head`; all of it when the file is
/// shorter) can start a file of format f; else what they should be.
std::string header_problem(InputFormat f, std::string_view head);

/// The whole file, read only when it is a regular file (or allowed), starts
/// like format f and is not larger than opt.max_bytes.
/// @throws std::runtime_error with a one-line message naming the file.
std::string read_file(const std::string& file, InputFormat f, const ReadOptions& opt = {});

/// The checks made before a mesh file is read (check_before_reading()).
void check_mesh_file(const std::string& file, InputFormat f, const ReadOptions& opt = {});

/// The format named by a file's extension.
/// @throws std::runtime_error naming the file for an extension not read.
InputFormat input_format(const std::string& file);

/// Parse a mesh from its text.
/// @param max_inflated  bytes that compressed data may inflate to (VTU with zlib)
ReadMesh parse_mesh(const std::string& file, InputFormat f, const std::string& text,
                    std::uint64_t max_inflated = std::numeric_limits<std::uint64_t>::max());

/// @throws std::runtime_error with a one-line message naming the file.
ReadMesh read_mesh(const std::string& file, const ReadOptions& opt = {});

}  // namespace pillow::io
