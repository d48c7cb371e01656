#pragma once
/// @file mesh_arrays.hpp
/// What every writer takes: points, cells in the internal Cube<D> order, and
/// named per-element arrays; plus the number formatting they share.

#include <array>
#include <iomanip>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "../kernel/mesh.hpp"
#include "../numerics/cube.hpp"

namespace pillow::io {

/// One per-element array written as cell data: integers (written without
/// a fraction) or reals.
struct CellField {
  std::string name;
  bool integer = false;
  std::vector<double> values;
};
using CellFields = std::vector<CellField>;

/// Points and cells (internal corner order) of any D-cube mesh, as written.
template <int D>
struct MeshArrays {
  const std::vector<Point<D>>& points;
  const std::vector<std::array<NodeId, Cube<D>::corners>>& cells;
};

/// How a VTK file's data is written. Binary: legacy `.vtk` in big-endian
/// blocks, `.vtu` as raw appended data; Zlib: `.vtu` as raw appended data,
/// each array zlib-compressed in 32 KiB blocks (a legacy `.vtk` has no
/// compression and is written as Binary). Other formats are text.
enum class Encoding { Ascii, Binary, Zlib };

/// Make `o` print doubles with enough digits to read back exactly.
inline void use_exact_numbers(std::ostream& o) { o << std::setprecision(std::numeric_limits<double>::max_digits10); }
template <int D>
void write_point(std::ostream& o, const Point<D>& x, const char* sep = " ") {
  for (int d = 0; d < 3; ++d) o << (d ? sep : "") << (d < D ? x[d] : 0.0);
  o << "\n";
}

}  // namespace pillow::io
