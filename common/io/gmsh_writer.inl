#pragma once
/// @file gmsh_writer.inl
/// Body of write_gmsh() (gmsh_writer.hpp).

#include "gmsh_writer.hpp"

namespace pillow::io {

template <int D>
void write_gmsh(std::ostream& o, const MeshArrays<D>& mesh, const CellFields& f) {
  use_exact_numbers(o);
  const auto perm = corner_of_format_vertex<D>(VertexOrder::Gmsh);
  const auto nn = static_cast<std::int64_t>(mesh.points.size()), ne = static_cast<std::int64_t>(mesh.cells.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < mesh.points.size(); ++k)
    for (int d = 0; d < D; ++d) {
      lo[d] = k ? std::min(lo[d], mesh.points[k][d]) : mesh.points[k][d];
      hi[d] = k ? std::max(hi[d], mesh.points[k][d]) : mesh.points[k][d];
    }
  o << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  // $Entities: numPoints numCurves numSurfaces numVolumes, then our one entity
  // (tag 1, bounding box, no physical tags, no bounding entities).
  o << "$Entities\n"
    << (D == 2 ? "0 0 1 0\n" : "0 0 0 1\n") << "1 " << lo[0] << " " << lo[1] << " " << lo[2] << " " << hi[0] << " "
    << hi[1] << " " << hi[2] << " 0 0\n$EndEntities\n";
  o << "$Nodes\n1 " << nn << " 1 " << nn << "\n" << D << " 1 0 " << nn << "\n";
  for (std::int64_t k = 0; k < nn; ++k) o << k + 1 << "\n";
  for (const auto& x : mesh.points) write_point<D>(o, x);
  o << "$EndNodes\n$Elements\n1 " << ne << " 1 " << ne << "\n" << D << " 1 " << (D == 2 ? 3 : 5) << " " << ne << "\n";
  for (std::int64_t e = 0; e < ne; ++e) {
    o << e + 1;
    for (int v = 0; v < Cube<D>::corners; ++v) o << " " << mesh.cells[static_cast<std::size_t>(e)][perm[v]] + 1;
    o << "\n";
  }
  o << "$EndElements\n";
  for (const CellField& a : f) {
    // string tags: name; real tags: time; integer tags: time step, components, count.
    o << "$ElementData\n1\n\"" << a.name << "\"\n1\n0\n3\n0\n1\n" << ne << "\n";
    for (std::int64_t e = 0; e < ne; ++e) {
      const double v = a.values[static_cast<std::size_t>(e)];
      o << e + 1 << " ";
      if (a.integer)
        o << static_cast<std::int64_t>(v);
      else
        o << (std::isinf(v) ? (v > 0 ? 1e30 : -1e30) : v);
      o << "\n";
    }
    o << "$EndElementData\n";
  }
}

}  // namespace pillow::io
