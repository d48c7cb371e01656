#pragma once
/// @file read_mesh.hpp
/// A quad (D = 2) or hex (D = 3) mesh as read from someone else's file, with
/// the file's own node and element ids kept for reports, and the step every
/// reader shares: sort the file's cells into the mesh's quads or hexes, the
/// lower-dimensional cells a file may carry beside them (boundary faces,
/// edges, points), and the other cells of the mesh's dimension (triangles,
/// tetrahedra, prisms, ...), which `pillowref check` reports; convert each
/// quad or hex from the format's vertex order to the internal Cube<D> order
/// through the named permutation of vertex_order.hpp.

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "../kernel/structured_grid.hpp"
#include "../numerics/cube.hpp"
#include "printable.hpp"
#include "vertex_order.hpp"

namespace pillow::io {

/// An unstructured quad or hex mesh as read.
struct ReadMesh {
  int dimension = 0;  ///< 2: quads, 3: hexes
  std::vector<Eigen::Vector3d> points;
  std::vector<std::int64_t> node_ids;            ///< the file's id of each point (VTK: its index; Gmsh: its tag)
  std::vector<std::vector<std::int64_t>> cells;  ///< quads or hexes, internal Cube<D> order, indices into points
  std::vector<std::int64_t> cell_ids;  ///< the file's id of each cell (VTK: index among all cells; Gmsh: element tag)
  /// A cell of the mesh's dimension that is not a quad or hex.
  struct OtherCell {
    std::int64_t id;
    std::string type;
  };
  std::vector<OtherCell> other_cells;
  std::int64_t lower_dimensional_cells = 0;              ///< points, edges or faces beside the cells (ignored)
  bool single_precision_points = false;                  ///< the file stores the points as 32-bit floats
  std::map<std::string, std::vector<double>> cell_data;  ///< one value per entry of cells, by name
};

/// Every reader error: one printable line naming the file (printable.hpp).
[[noreturn]] void read_error(const std::string& file, const std::string& what);

/// A node id, offset or cell type read as a number: an integer in
/// [-2^53, 2^53], else an error naming the file and `what`.
std::int64_t integer_value(double v, const std::string& file, const std::string& what);

/// integer_value() with its message made only for the error: what() -> std::string
/// (readers call this once per node of every cell).
template <class What>
requires std::invocable<What> std::int64_t integer_value(double v, const std::string& file, What&& what) {
  if (std::abs(v) <= 9007199254740992.0 && v == std::floor(v)) return static_cast<std::int64_t>(v);
  return integer_value(v, file, std::string(what()));
}

/// @throws naming the first node whose coordinates are not finite numbers
///         within +-kMaxCoordinate (structured_grid.hpp): the commands that
///         measure elements refuse such a mesh; `pillowref check` reports
///         every such node as bad_coordinate instead.
void require_finite_points(const ReadMesh& m, const std::string& file);

/// @throws naming the file when the mesh holds anything but quads or hexes.
void require_only_cubes(const ReadMesh& m, const std::string& file);

/// One cell as a format describes it, before sorting.
struct FileCell {
  std::int64_t id;                  ///< the file's element id
  int dimension;                    ///< 0..3
  bool cube;                        ///< a linear quad (dimension 2) or hex (dimension 3)
  const char* format;               ///< "VTK" or "Gmsh", for messages (type())
  const char* name;                 ///< the format's name for the type, for messages (a literal)
  int type_number;                  ///< the format's number for the type
  std::vector<std::int64_t> nodes;  ///< indices into points, in the format's vertex order
  bool bit_order = false;           ///< nodes already in the internal bit order (VTK pixel and voxel)
  /// "VTK hexahedron (type 12)": made only for a message.
  std::string type() const { return std::string(format) + " " + name + " (type " + std::to_string(type_number) + ")"; }
};

/// The reader's common end (see the file comment).
/// @param cells      every cell of the file, in file order
/// @param cell_data  arrays over `cells` (one value each); kept for the quads or hexes
/// @param to_internal_2d, to_internal_3d  the format's named permutations: entry v is the internal corner of format
/// vertex v
ReadMesh finish_read(const std::string& file, std::vector<Eigen::Vector3d> points, std::vector<std::int64_t> node_ids,
                     const std::vector<FileCell>& cells, const std::map<std::string, std::vector<double>>& cell_data,
                     const std::array<int, 4>& to_internal_2d, const std::array<int, 8>& to_internal_3d);

}  // namespace pillow::io
