#pragma once
/// @file exodus_writer.hpp
/// Exodus II output through Debian's libexodusii (optional at build time:
/// CMake defines it when it finds exodusII.h and the library; without it the
/// writer throws a one-line error saying so). One element block (QUAD4 or
/// HEX8, Exodus vertex order through vertex_order.hpp), 1-based
/// connectivity, each cell field an element variable at time step 1.

#include <string>
#include <vector>

#include "mesh_arrays.hpp"
#include "vertex_order.hpp"

namespace pillow::io {

/// True when this build can write Exodus II.
bool exodus_available();

/// Write the Exodus II file `file` (the caller's temporary; it renames it).
/// @param path        the output as the user named it, for messages
/// @param dimension   2 or 3
/// @param xyz         3 coordinates per node
/// @param connectivity 2^dimension 1-based node numbers per element, Exodus order
/// @throws std::runtime_error naming the path when the library fails or is absent.
void write_exodus_file(const std::string& path, const std::string& file, int dimension, const std::vector<double>& xyz,
                       const std::vector<int>& connectivity, const CellFields& fields);

template <int D>
void write_exodus(const std::string& path, const std::string& file, const MeshArrays<D>& mesh, const CellFields& f);

extern template void write_exodus<2>(const std::string& path, const std::string& file, const MeshArrays<2>& mesh,
                                     const CellFields& f);
extern template void write_exodus<3>(const std::string& path, const std::string& file, const MeshArrays<3>& mesh,
                                     const CellFields& f);

}  // namespace pillow::io
