#pragma once
/// @file mesh_writer.inl
/// Bodies of mesh_writer.hpp's write_mesh().

#include "abaqus_writer.hpp"
#include "exodus_writer.hpp"
#include "gmsh_writer.hpp"
#include "mesh_writer.hpp"
#include "vtk_writer.hpp"

namespace pillow::io {

template <int D>
void write_mesh(OutputFile& out, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc) {
  switch (output_format(out.path())) {
    case MeshFormat::Vtu:
      write_vtu<D>(out.stream(), mesh, f, enc);
      break;
    case MeshFormat::LegacyVtk:
      write_legacy_vtk<D>(out.stream(), mesh, f, enc);
      break;
    case MeshFormat::Gmsh:
      write_gmsh<D>(out.stream(), mesh, f);
      break;
    case MeshFormat::Abaqus:
      write_abaqus<D>(out.stream(), mesh, f);
      break;
    case MeshFormat::Exodus:
      write_exodus<D>(out.path(), out.temporary_path(), mesh, f);
      break;
  }
}

template <int D>
void write_mesh(const std::string& path, const MeshArrays<D>& mesh, const CellFields& f, Encoding enc) {
  const auto out = open_mesh_output(path);
  write_mesh<D>(*out, mesh, f, enc);
  commit_together({out.get()});
}

template <int D>
void write_mesh(const std::string& path, const Mesh<D>& mesh, const CellFields& f, Encoding enc) {
  write_mesh<D>(path, MeshArrays<D>{mesh.points(), mesh.elements()}, f, enc);
}

}  // namespace pillow::io
