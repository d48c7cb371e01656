/// @file mesh_reader.cpp
/// Reading a mesh by its extension (mesh_reader.hpp).

#include "mesh_reader.hpp"

namespace pillow::io {

bool has_extension(const std::string& path, const std::string& ext) {
  return path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

std::string header_problem(InputFormat f, std::string_view head) {
  auto skip_space = [&](std::string_view s) {
    if (s.substr(0, 3) == "\xef\xbb\xbf") s.remove_prefix(3);  // a UTF-8 byte order mark
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r' || s.front() == '\n'))
      s.remove_prefix(1);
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
      if (skip_space(head).substr(0, 11) != "$MeshFormat")
        return "line 1: not a Gmsh file (it does not start with $MeshFormat)";
      return "";
  }
  return "";
}

std::string read_file(const std::string& file, InputFormat f, const ReadOptions& opt) {
  return read_whole_file(file, "a mesh file", opt, [f](std::string_view head) { return header_problem(f, head); });
}

void check_mesh_file(const std::string& file, InputFormat f, const ReadOptions& opt) {
  check_before_reading(file, "a mesh file", opt, [f](std::string_view head) { return header_problem(f, head); });
}

InputFormat input_format(const std::string& file) {
  if (has_extension(file, ".vtk")) return InputFormat::LegacyVtk;
  if (has_extension(file, ".vtu")) return InputFormat::Vtu;
  if (has_extension(file, ".msh")) return InputFormat::Gmsh;
  read_error(file, "unknown mesh format (read: .vtk, .vtu, .msh)");
}

ReadMesh parse_mesh(const std::string& file, InputFormat f, const std::string& text, std::uint64_t max_inflated) {
  switch (f) {
    case InputFormat::LegacyVtk:
      return read_legacy_vtk(file, text);
    case InputFormat::Vtu:
      return read_vtu(file, text, max_inflated);
    case InputFormat::Gmsh:
      return read_gmsh(file, text);
  }
  read_error(file, "unknown mesh format");
}

ReadMesh read_mesh(const std::string& file, const ReadOptions& opt) {
  const InputFormat f = input_format(file);
  return parse_mesh(file, f, read_file(file, f, opt), opt.max_bytes);
}

}  // namespace pillow::io
