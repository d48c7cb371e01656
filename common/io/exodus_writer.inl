#pragma once
/// @file exodus_writer.inl
/// Body of write_exodus() (exodus_writer.hpp): the mesh in Exodus order for the library call.

#include "exodus_writer.hpp"

namespace pillow::io {

template <int D>
void write_exodus(const std::string& path, const std::string& file, const MeshArrays<D>& mesh, const CellFields& f) {
  const auto perm = corner_of_format_vertex<D>(VertexOrder::Exodus);
  std::vector<double> xyz;
  for (const auto& x : mesh.points)
    for (int d = 0; d < 3; ++d) xyz.push_back(d < D ? x[d] : 0.0);
  std::vector<int> con;
  for (const auto& c : mesh.cells)
    for (int v = 0; v < Cube<D>::corners; ++v) con.push_back(c[perm[v]] + 1);
  write_exodus_file(path, file, D, xyz, con, f);
}

}  // namespace pillow::io
