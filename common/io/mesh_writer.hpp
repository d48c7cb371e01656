#pragma once
/// @file mesh_writer.hpp
/// Write a mesh by its extension: .vtu (VTK XML), .vtk (legacy VTK), .msh
/// (Gmsh 4.1 ASCII), .inp (Abaqus), .exo or .e (Exodus II, when built with
/// it). Complete or not at all (output_file.hpp): the writers stream into an
/// OutputFile, which the caller commits, alone or together with the run's
/// other outputs.

#include <memory>
#include <stdexcept>
#include <string>

#include "abaqus_writer.hpp"
#include "exodus_writer.hpp"
#include "gmsh_writer.hpp"
#include "mesh_reader.hpp"
#include "output_file.hpp"
#include "vtk_writer.hpp"

namespace pillow::io {

/// The extensions write_mesh knows, for messages.
inline const char* writable_formats() { return ".vtu, .vtk, .msh, .inp, .exo"; }

enum class MeshFormat { Vtu, LegacyVtk, Gmsh, Abaqus, Exodus };

/// The output format of a path, by extension.
/// @throws std::runtime_error naming the path on an unknown extension.
inline MeshFormat output_format(const std::string& path) {
  if (has_extension(path, ".vtu")) return MeshFormat::Vtu;
  if (has_extension(path, ".vtk")) return MeshFormat::LegacyVtk;
  if (has_extension(path, ".msh")) return MeshFormat::Gmsh;
  if (has_extension(path, ".inp")) return MeshFormat::Abaqus;
  if (has_extension(path, ".exo") || has_extension(path, ".e")) return MeshFormat::Exodus;
  throw std::runtime_error(path + ": unknown output format (use " + writable_formats() + ")");
}

/// An output for a mesh file: the temporary its format needs (Exodus II is
/// written by its library, by name). Nothing is written yet.
inline std::unique_ptr<OutputFile> open_mesh_output(const std::string& path) {
  const MeshFormat f = output_format(path);
  if (f == MeshFormat::Exodus && !exodus_available())
    throw std::runtime_error(path + ": this build has no Exodus II writer (install libexodusii-dev and rebuild)");
  return std::make_unique<OutputFile>(path, f == MeshFormat::Exodus ? OutputFile::Temporary::Named : OutputFile::Temporary::Unnamed);
}

/// Write the mesh into `out` (opened by open_mesh_output); commit it after.
/// @param enc  ASCII or binary for the VTK formats; the others are ASCII (MSH,
///             Abaqus) or binary by nature (Exodus).
template <int D>
void write_mesh(OutputFile& out, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii) {
  switch (output_format(out.path())) {
    case MeshFormat::Vtu: write_vtu<D>(out.stream(), mesh, f, enc); break;
    case MeshFormat::LegacyVtk: write_legacy_vtk<D>(out.stream(), mesh, f, enc); break;
    case MeshFormat::Gmsh: write_gmsh<D>(out.stream(), mesh, f); break;
    case MeshFormat::Abaqus: write_abaqus<D>(out.stream(), mesh, f); break;
    case MeshFormat::Exodus: write_exodus<D>(out.path(), out.temporary_path(), mesh, f); break;
  }
}

/// Write and commit one mesh file.
/// @throws std::runtime_error naming the path on an unknown extension or a failed write.
template <int D>
void write_mesh(const std::string& path, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii) {
  const auto out = open_mesh_output(path);
  write_mesh<D>(*out, mesh, f, enc);
  commit_together({out.get()});
}
template <int D>
void write_mesh(const std::string& path, const Mesh<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii) {
  write_mesh<D>(path, MeshArrays<D>{mesh.points(), mesh.elements()}, f, enc);
}

}  // namespace pillow::io
