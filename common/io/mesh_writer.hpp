#pragma once
/// @file mesh_writer.hpp
/// Write a mesh by its extension: .vtu (VTK XML), .vtk (legacy VTK), .msh
/// (Gmsh 4.1 ASCII), .inp (Abaqus), .exo or .e (Exodus II, when built with
/// it). Complete or not at all (atomic_file.hpp).

#include <stdexcept>
#include <string>

#include "abaqus_writer.hpp"
#include "atomic_file.hpp"
#include "exodus_writer.hpp"
#include "gmsh_writer.hpp"
#include "mesh_reader.hpp"
#include "vtk_writer.hpp"

namespace pillow::io {

/// The extensions write_mesh knows, for messages.
inline const char* writable_formats() { return ".vtu, .vtk, .msh, .inp, .exo"; }

/// @param enc  ASCII or binary for the VTK formats; the others are ASCII (MSH,
///             Abaqus) or binary by nature (Exodus).
/// @throws std::runtime_error naming the path on an unknown extension or a failed write.
template <int D>
void write_mesh(const std::string& path, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii) {
  if (has_extension(path, ".vtu")) write_file_atomically(path, to_vtu<D>(mesh, f, enc));
  else if (has_extension(path, ".vtk")) write_file_atomically(path, to_legacy_vtk<D>(mesh, f, enc));
  else if (has_extension(path, ".msh")) write_file_atomically(path, to_gmsh<D>(mesh, f));
  else if (has_extension(path, ".inp")) write_file_atomically(path, to_abaqus<D>(mesh, f));
  else if (has_extension(path, ".exo") || has_extension(path, ".e")) write_exodus<D>(path, mesh, f);
  else throw std::runtime_error(path + ": unknown output format (use " + writable_formats() + ")");
}
template <int D>
void write_mesh(const std::string& path, const Mesh<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii) {
  write_mesh<D>(path, MeshArrays<D>{mesh.points(), mesh.elements()}, f, enc);
}

}  // namespace pillow::io
