/// @file io3.cpp
/// The writers compiled for D = 3.

#include "abaqus_writer.inl"
#include "exodus_writer.inl"
#include "gmsh_writer.inl"
#include "mesh_writer.inl"
#include "vtk_writer.inl"

namespace pillow::io {

template CellFields cell_fields<3>(const Mesh<3>& mesh, const UniformRefinementZone<3>& urz);
template CellFields cell_fields<3>(const WholeMesh<3>& mesh, const UniformRefinementZone<3>& urz);
template void write_vtu<3>(std::ostream& o, const MeshArrays<3>& mesh, const CellFields& f, Encoding enc);
template void write_legacy_vtk<3>(std::ostream& o, const MeshArrays<3>& mesh, const CellFields& f, Encoding enc);
template void write_gmsh<3>(std::ostream& o, const MeshArrays<3>& mesh, const CellFields& f);
template void write_abaqus<3>(std::ostream& o, const MeshArrays<3>& mesh, const CellFields& f);
template void write_exodus<3>(const std::string& path, const std::string& file, const MeshArrays<3>& mesh,
                              const CellFields& f);
template void write_mesh<3>(OutputFile&, const MeshArrays<3>&, const CellFields&, Encoding);
template void write_mesh<3>(const std::string&, const MeshArrays<3>&, const CellFields&, Encoding);
template void write_mesh<3>(const std::string&, const Mesh<3>&, const CellFields&, Encoding);

}  // namespace pillow::io
