/// @file mesh_writer.cpp
/// Choosing the writer by extension (mesh_writer.hpp).

#include "mesh_writer.hpp"

namespace pillow::io {

const char* writable_formats() { return ".vtu, .vtk, .msh, .inp, .exo"; }

MeshFormat output_format(const std::string& path) {
  if (has_extension(path, ".vtu")) return MeshFormat::Vtu;
  if (has_extension(path, ".vtk")) return MeshFormat::LegacyVtk;
  if (has_extension(path, ".msh")) return MeshFormat::Gmsh;
  if (has_extension(path, ".inp")) return MeshFormat::Abaqus;
  if (has_extension(path, ".exo") || has_extension(path, ".e")) return MeshFormat::Exodus;
  throw std::runtime_error(path + ": unknown output format (use " + writable_formats() + ")");
}

std::unique_ptr<OutputFile> open_mesh_output(const std::string& path) {
  const MeshFormat f = output_format(path);
  if (f == MeshFormat::Exodus && !exodus_available())
    throw std::runtime_error(path + ": this build has no Exodus II writer (install libexodusii-dev and rebuild)");
  return std::make_unique<OutputFile>(
      path, f == MeshFormat::Exodus ? OutputFile::Temporary::Named : OutputFile::Temporary::Unnamed);
}

}  // namespace pillow::io
