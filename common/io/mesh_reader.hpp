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

inline bool has_extension(const std::string& path, const std::string& ext) {
  return path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

/// The mesh formats read, by extension.
enum class InputFormat { LegacyVtk, Vtu, Gmsh };

/// Whether the first bytes of a file (`head`; all of it when the file is
/// shorter) can start a file of format f; else what they should be.
inline std::string header_problem(InputFormat f, std::string_view head) {
  auto skip_space = [&](std::string_view s) {
    if (s.substr(0, 3) == "\xef\xbb\xbf") s.remove_prefix(3);  // a UTF-8 byte order mark
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r' || s.front() == '\n')) s.remove_prefix(1);
    return s;
  };
  switch (f) {
    case InputFormat::LegacyVtk:
      if (head.substr(0, 14) != "# vtk DataFile") return "line 1: not a legacy VTK file (no '# vtk DataFile' header)";
      return "";
    case InputFormat::Vtu: {
      const std::string_view s = skip_space(head);
      if (s.empty() || s.front() != '<' || head.find("<VTKFile") == std::string_view::npos)
        return "not a VTK XML file (no <VTKFile> element in its first " + std::to_string(kHeaderBytes / 1024) + " KiB)";
      return "";
    }
    case InputFormat::Gmsh:
      if (skip_space(head).substr(0, 11) != "$MeshFormat") return "line 1: not a Gmsh file (it does not start with $MeshFormat)";
      return "";
  }
  return "";
}

/// The whole file, read only when it is a regular file (or allowed), starts
/// like format f and is not larger than opt.max_bytes.
/// @throws std::runtime_error with a one-line message naming the file.
inline std::string read_file(const std::string& file, InputFormat f, const ReadOptions& opt = {}) {
  return read_whole_file(file, "a mesh file", opt, [f](std::string_view head) { return header_problem(f, head); });
}

/// The checks made before a mesh file is read (check_before_reading()).
inline void check_mesh_file(const std::string& file, InputFormat f, const ReadOptions& opt = {}) {
  check_before_reading(file, "a mesh file", opt, [f](std::string_view head) { return header_problem(f, head); });
}

/// The format named by a file's extension.
/// @throws std::runtime_error naming the file for an extension not read.
inline InputFormat input_format(const std::string& file) {
  if (has_extension(file, ".vtk")) return InputFormat::LegacyVtk;
  if (has_extension(file, ".vtu")) return InputFormat::Vtu;
  if (has_extension(file, ".msh")) return InputFormat::Gmsh;
  read_error(file, "unknown mesh format (read: .vtk, .vtu, .msh)");
}

/// Parse a mesh from its text.
/// @param max_inflated  bytes that compressed data may inflate to (VTU with zlib)
inline ReadMesh parse_mesh(const std::string& file, InputFormat f, const std::string& text,
                           std::uint64_t max_inflated = std::numeric_limits<std::uint64_t>::max()) {
  switch (f) {
    case InputFormat::LegacyVtk: return read_legacy_vtk(file, text);
    case InputFormat::Vtu: return read_vtu(file, text, max_inflated);
    case InputFormat::Gmsh: return read_gmsh(file, text);
  }
  read_error(file, "unknown mesh format");
}

/// @throws std::runtime_error with a one-line message naming the file.
inline ReadMesh read_mesh(const std::string& file, const ReadOptions& opt = {}) {
  const InputFormat f = input_format(file);
  return parse_mesh(file, f, read_file(file, f, opt), opt.max_bytes);
}

}  // namespace pillow::io
