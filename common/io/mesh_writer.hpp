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
const char* writable_formats();

enum class MeshFormat { Vtu, LegacyVtk, Gmsh, Abaqus, Exodus };

/// The output format of a path, by extension.
/// @throws std::runtime_error naming the path on an unknown extension.
MeshFormat output_format(const std::string& path);

/// An output for a mesh file: the temporary its format needs (Exodus II is
/// written by its library, by name). Nothing is written yet.
std::unique_ptr<OutputFile> open_mesh_output(const std::string& path);

/// Write the mesh into `out` (opened by open_mesh_output); commit it after.
/// @param enc  ASCII or binary for the VTK formats; the others are ASCII (MSH,
///             Abaqus) or binary by nature (Exodus).
template <int D>
void write_mesh(OutputFile& out, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii);

/// Write and commit one mesh file.
/// @throws std::runtime_error naming the path on an unknown extension or a failed write.
template <int D>
void write_mesh(const std::string& path, const MeshArrays<D>& mesh, const CellFields& f,
                Encoding enc = Encoding::Ascii);
template <int D>
void write_mesh(const std::string& path, const Mesh<D>& mesh, const CellFields& f, Encoding enc = Encoding::Ascii);

extern template void write_mesh<2>(OutputFile&, const MeshArrays<2>&, const CellFields&, Encoding);
extern template void write_mesh<3>(OutputFile&, const MeshArrays<3>&, const CellFields&, Encoding);
extern template void write_mesh<2>(const std::string&, const MeshArrays<2>&, const CellFields&, Encoding);
extern template void write_mesh<3>(const std::string&, const MeshArrays<3>&, const CellFields&, Encoding);
extern template void write_mesh<2>(const std::string&, const Mesh<2>&, const CellFields&, Encoding);
extern template void write_mesh<3>(const std::string&, const Mesh<3>&, const CellFields&, Encoding);

}  // namespace pillow::io
