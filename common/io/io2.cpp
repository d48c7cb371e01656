/// @file io2.cpp
/// The writers compiled for D = 2.

#include "abaqus_writer.inl"
#include "exodus_writer.inl"
#include "gmsh_writer.inl"
#include "mesh_writer.inl"
#include "vtk_writer.inl"

namespace pillow::io {

template CellFields cell_fields<2>(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz);
template CellFields cell_fields<2>(const WholeMesh<2>& mesh, const UniformRefinementZone<2>& urz);
template void write_vtu<2>(std::ostream& o, const MeshArrays<2>& mesh, const CellFields& f, Encoding enc);
template void write_legacy_vtk<2>(std::ostream& o, const MeshArrays<2>& mesh, const CellFields& f, Encoding enc);
template void write_gmsh<2>(std::ostream& o, const MeshArrays<2>& mesh, const CellFields& f);
template void write_abaqus<2>(std::ostream& o, const MeshArrays<2>& mesh, const CellFields& f);
template void write_exodus<2>(const std::string& path, const std::string& file, const MeshArrays<2>& mesh,
                              const CellFields& f);
template void write_mesh<2>(OutputFile&, const MeshArrays<2>&, const CellFields&, Encoding);
template void write_mesh<2>(const std::string&, const MeshArrays<2>&, const CellFields&, Encoding);
template void write_mesh<2>(const std::string&, const Mesh<2>&, const CellFields&, Encoding);

}  // namespace pillow::io
