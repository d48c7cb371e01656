#pragma once
/// @file mesh_reader.hpp
/// Read a quad or hex mesh by its extension: .vtk (legacy VTK, ASCII or
/// binary), .vtu (VTK XML), .msh (Gmsh 4.1 or 2.2 ASCII).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gmsh_reader.hpp"
#include "read_mesh.hpp"
#include "vtk_legacy_reader.hpp"
#include "vtu_reader.hpp"

namespace pillow::io {

inline bool has_extension(const std::string& path, const std::string& ext) {
  return path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

inline std::string read_file(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) read_error(file, "is a directory, not a mesh file");
  std::ifstream in(file, std::ios::binary);
  if (!in) read_error(file, "cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// @throws std::runtime_error with a one-line message naming the file.
inline ReadMesh read_mesh(const std::string& file) {
  const bool vtk = has_extension(file, ".vtk"), vtu = has_extension(file, ".vtu"), msh = has_extension(file, ".msh");
  if (!vtk && !vtu && !msh) read_error(file, "unknown mesh format (read: .vtk, .vtu, .msh)");
  const std::string text = read_file(file);
  return vtk ? read_legacy_vtk(file, text) : vtu ? read_vtu(file, text) : read_gmsh(file, text);
}

}  // namespace pillow::io
