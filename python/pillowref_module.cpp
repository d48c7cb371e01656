/// @file pillowref_module.cpp
/// The Python module `pillowref` (pybind11, for Debian's /usr/bin/python3):
/// refine, check and quality on numpy arrays, on top of the command line's
/// layer (common/app/) so that a refinement from Python is the one
/// `pillowref refine` makes, claims, summary and cell data alike. Every
/// refusal is a ValueError with the command line's one-line message.
///
///   import pillowref
///   m = pillowref.refine(shape=(12, 12, 12), select=["box:4:6,4:6,4:6"], alternative="D")
///   m.points, m.cells, m.cell_data, m.summary, m.to_meshio()
///   pillowref.check(m.points, m.cells, original=(12, 12, 12), select=["box:4:6,4:6,4:6"])
///   pillowref.quality(m.points, m.cells)
///
/// Cells are in VTK's vertex order (VTK_QUAD, VTK_HEXAHEDRON), as meshio and
/// every file pillowref writes have them; points are (N, 3), z = 0 in 2D.

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "../common/app/named_shapes.hpp"
#include "../common/app/refine_command.hpp"
#include "../common/check/external/mesh_check.hpp"
#include "../common/io/printable.hpp"
#include "../common/io/vertex_order.hpp"
#include "../common/numerics/conflict_order.hpp"
#include "../common/quality/quality_report.hpp"

namespace py = pybind11;
using namespace pillow;

namespace {

/// A JSON document as the Python object json.loads gives.
py::object python_value(const std::string& json_text) { return py::module_::import("json").attr("loads")(json_text); }

/// What refine returns: arrays, cell data and the summary.
struct Refinement {
  int dimension = 0;
  py::array_t<double> points;
  py::array_t<std::int64_t> cells;
  py::dict cell_data;
  py::object summary;
  bool ok = false;

  py::object to_meshio() const {
    py::module_ meshio = py::module_::import("meshio");
    py::dict wrapped;  // meshio: one list of arrays per name, one array per cell block
    for (auto item : cell_data) {
      py::list one;
      one.append(item.second);
      wrapped[item.first] = one;
    }
    py::list blocks;
    blocks.append(py::make_tuple(dimension == 2 ? "quad" : "hexahedron", cells));
    return meshio.attr("Mesh")(points, blocks, py::arg("cell_data") = wrapped);
  }
};

/// Ω_URZ from `select`: a numpy mask of the grid's shape (indexed [i, j(, k)]),
/// a list of --select specs ("box:a:b,c:d", "sphere:..."), or None.
template <int D>
void apply_select(const py::object& select, const StructuredGrid<D>& grid, UniformRefinementZone<D>& zone) {
  if (select.is_none()) return;
  if (py::isinstance<py::array>(select)) {
    const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> mask(select);
    if (mask.ndim() != D) throw std::invalid_argument("select: the mask has " + std::to_string(mask.ndim()) + " axes, the grid " + std::to_string(D));
    for (int d = 0; d < D; ++d)
      if (mask.shape(d) != grid.extent(d))
        throw std::invalid_argument("select: the mask's axis " + std::to_string(d + 1) + " has " + std::to_string(mask.shape(d)) + " cells, the grid " +
                                    std::to_string(grid.extent(d)));
    const std::int64_t* m = mask.data();
    for_each_index(Index<D>{}, grid.extents(), [&](const Index<D>& c) {
      std::int64_t flat = 0;  // C order: the last axis fastest
      for (int d = 0; d < D; ++d) flat = flat * grid.extent(d) + c[d];
      if (m[flat]) zone.set(c, true);
    });
    return;
  }
  for (const auto& spec : select.cast<std::vector<std::string>>()) app::apply_selection<D>(spec, true, grid, zone);
}

template <int D>
Refinement refine_d(const std::vector<int>& extents, const std::string& shape_name, const py::object& select, const RefinementOptions& opt,
                    const SmoothOptions& sopt, const std::optional<py::array_t<double>>& nodes) {
  app::RefineRequest q;
  q.grid = extents;
  q.shape = shape_name;
  auto [built, zone] = app::build_problem<D>(q, false);
  if (nodes) {
    const auto n = nodes->template unchecked<2>();
    if (n.shape(0) != built.node_count() || n.shape(1) != D)
      throw std::invalid_argument("nodes: expected " + std::to_string(built.node_count()) + " x " + std::to_string(D) + " coordinates");
    std::vector<Point<D>> x(static_cast<std::size_t>(n.shape(0)));
    for (py::ssize_t k = 0; k < n.shape(0); ++k)
      for (int d = 0; d < D; ++d) x[static_cast<std::size_t>(k)][d] = n(k, d);
    built = StructuredGrid<D>(built.extents(), x);
    const check::Report oriented = check::positively_oriented(built);
    if (!oriented.ok) throw std::invalid_argument("nodes: " + oriented.first);
  }
  apply_select<D>(select, built, zone);
  if (zone.empty()) throw std::invalid_argument("refine: the selection is empty (no cell of the grid is selected)");
  const auto grid = std::make_shared<const StructuredGrid<D>>(std::move(built));
  const app::Refined<D> r = app::refine_problem<D>(grid, zone, opt, sopt, false);
  const Mesh<D>& mesh = r.checked.result.mesh;
  Refinement out;
  out.dimension = D;
  out.ok = r.ok;
  out.points = py::array_t<double>({static_cast<py::ssize_t>(mesh.node_count()), py::ssize_t{3}});
  auto p = out.points.mutable_unchecked<2>();
  for (NodeId n = 0; n < mesh.node_count(); ++n)
    for (int d = 0; d < 3; ++d) p(n, d) = d < D ? mesh.x(n)[d] : 0.0;
  const auto perm = corner_of_format_vertex<D>(VertexOrder::Vtk);
  out.cells = py::array_t<std::int64_t>({static_cast<py::ssize_t>(mesh.element_count()), static_cast<py::ssize_t>(Cube<D>::corners)});
  auto c = out.cells.mutable_unchecked<2>();
  for (ElementId e = 0; e < mesh.element_count(); ++e)
    for (int v = 0; v < Cube<D>::corners; ++v) c(e, v) = mesh.element(e)[perm[v]];
  for (const io::CellField& f : r.fields) {
    if (f.integer) {
      py::array_t<std::int64_t> a(static_cast<py::ssize_t>(f.values.size()));
      auto w = a.mutable_unchecked<1>();
      for (std::size_t k = 0; k < f.values.size(); ++k) w(static_cast<py::ssize_t>(k)) = static_cast<std::int64_t>(f.values[k]);
      out.cell_data[py::str(f.name)] = a;
    } else {
      out.cell_data[py::str(f.name)] = py::array_t<double>(static_cast<py::ssize_t>(f.values.size()), f.values.data());
    }
  }
  out.summary = python_value(to_json(r.summary).dump());
  return out;
}

/// A read mesh from numpy arrays (cells in VTK order), as check_mesh takes it.
io::ReadMesh read_arrays(const py::array_t<double>& points, const py::array_t<std::int64_t>& cells) {
  const auto p = points.unchecked<2>();
  const auto c = cells.unchecked<2>();
  if (p.shape(1) != 2 && p.shape(1) != 3) throw std::invalid_argument("points: expected N x 2 or N x 3 coordinates");
  if (c.shape(1) != 4 && c.shape(1) != 8) throw std::invalid_argument("cells: expected 4 (quads) or 8 (hexes) nodes a cell");
  io::ReadMesh m;
  m.dimension = c.shape(1) == 4 ? 2 : 3;
  for (py::ssize_t k = 0; k < p.shape(0); ++k) {
    m.points.emplace_back(p(k, 0), p(k, 1), p.shape(1) == 3 ? p(k, 2) : 0.0);
    m.node_ids.push_back(k);
  }
  const auto to_internal_2d = io::corners_2d(VertexOrder::Vtk);
  const auto to_internal_3d = io::corners_3d(VertexOrder::Vtk);
  for (py::ssize_t e = 0; e < c.shape(0); ++e) {
    std::vector<std::int64_t> v(static_cast<std::size_t>(c.shape(1)));
    for (py::ssize_t k = 0; k < c.shape(1); ++k) {
      const std::int64_t n = c(e, k);
      if (n < 0 || n >= p.shape(0)) throw std::invalid_argument("cells: cell " + std::to_string(e) + " refers to node " + std::to_string(n) + ", which is not in points");
      v[static_cast<std::size_t>(m.dimension == 2 ? to_internal_2d[static_cast<std::size_t>(k)] : to_internal_3d[static_cast<std::size_t>(k)])] = n;
    }
    m.cells.push_back(std::move(v));
    m.cell_ids.push_back(e);
  }
  return m;
}

template <int D>
py::object check_d(const io::ReadMesh& m, const std::optional<std::vector<int>>& original, const py::object& select, int expect, double tolerance) {
  std::optional<check::OriginalDomain<D>> domain;
  if (original) {
    app::RefineRequest q;
    q.grid = *original;
    auto [grid, zone] = app::build_problem<D>(q, false);
    apply_select<D>(select, grid, zone);
    domain = check::original_from_grid<D>(grid, zone.empty() ? nullptr : &zone);
  } else if (!select.is_none()) {
    throw std::invalid_argument("check: select needs the original grid (original=(nx, ny[, nz]))");
  }
  check::MeshCheckOptions opt;
  opt.expect = expect;
  opt.tolerance = tolerance;
  const check::MeshCheckReport r = check::check_mesh<D>(m, "arrays", domain, opt);
  return python_value(check::to_json(r).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

template <int D>
py::dict quality_d(const io::ReadMesh& m) {
  std::vector<CornerPoints<D>> corners;
  for (const auto& c : m.cells) {
    CornerPoints<D> x;
    for (int k = 0; k < Cube<D>::corners; ++k) x[k] = m.points[static_cast<std::size_t>(c[static_cast<std::size_t>(k)])].template head<D>();
    corners.push_back(x);
  }
  const QualityReport r = quality_report<D>(corners);
  py::dict out;
  for (std::size_t k = 0; k < all_metrics.size(); ++k)
    out[py::str(std::string(metric_name(all_metrics[k])))] = py::array_t<double>(static_cast<py::ssize_t>(r.values[k].size()), r.values[k].data());
  out["stats"] = python_value(to_json(r).dump());
  return out;
}

/// Run f; a std::exception becomes a ValueError with its one printable line.
template <class F>
auto one_line_errors(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const py::error_already_set&) {
    throw;
  } catch (const std::exception& e) {
    throw py::value_error(io::printable(e.what()));
  }
}

}  // namespace

PYBIND11_MODULE(pillowref, m) {
  m.doc() = "Conformal two-refinement by pillowing of structured quad and hex grids (Malone, BYU): the reference implementation";

  py::class_<Refinement>(m, "Refinement", "A refined mesh: points (N x 3), cells (E x 4 or 8, VTK order), cell_data, summary")
      .def_readonly("dimension", &Refinement::dimension)
      .def_readonly("points", &Refinement::points)
      .def_readonly("cells", &Refinement::cells)
      .def_readonly("cell_data", &Refinement::cell_data)
      .def_readonly("summary", &Refinement::summary)
      .def_readonly("ok", &Refinement::ok, "every claim of the register holds")
      .def("to_meshio", &Refinement::to_meshio, "the mesh as a meshio.Mesh (meshio must be importable)")
      .def("__repr__", [](const Refinement& r) {
        return "<pillowref.Refinement " + std::to_string(r.cells.shape(0)) + (r.dimension == 2 ? " quads" : " hexes") + ">";
      });

  m.def(
      "refine",
      [](const py::object& shape, const py::object& select, const std::string& alternative, const std::string& smooth, int pair_offset,
         const std::optional<std::vector<int>>& axes, bool saddle_repair, bool whole_cell, const std::optional<py::array_t<double>>& nodes,
         int refinement, int threads) {
        return one_line_errors([&] {
          std::vector<int> extents;
          std::string name;
          if (py::isinstance<py::str>(shape)) name = shape.cast<std::string>();
          else extents = shape.cast<std::vector<int>>();
          if (name.empty() && extents.size() != 2 && extents.size() != 3) throw std::invalid_argument("shape: give 2 (2D) or 3 (3D) cell counts, or a built-in shape's name");
          int dimension = static_cast<int>(extents.size());
          if (!name.empty()) {
            dimension = 3;
            for (const auto& s : app::named_shapes<2>())
              if (s.name == name) dimension = 2;
          }
          RefinementOptions opt;
          const auto alt = parse_alternative(alternative);
          if (!alt) throw std::invalid_argument("--alternative " + alternative + ": expected A, B, C or D");
          opt.alternative = *alt;
          opt.pair_offset = pair_offset;
          opt.saddle_repair = saddle_repair;
          opt.refinement = refinement;
          opt.selection = whole_cell ? ShrinkSetSelection::WholeCell : ShrinkSetSelection::Element;
          if (axes)
            for (int a : *axes) opt.axes.push_back(a - 1);
          SmoothOptions sopt;
          const auto method = parse_smooth_method(smooth);
          if (!method) throw std::invalid_argument("--smooth " + smooth + ": expected none, laplace or optimize");
          sopt.method = *method;
          sopt.scope = sopt.method == SmoothMethod::Laplace ? SmoothScope::Created : SmoothScope::All;
          sopt.threads = resolve_threads(threads);
          if (dimension == 2) {
            pass_axes<2>(opt);
            return refine_d<2>(extents, name, select, opt, sopt, nodes);
          }
          pass_axes<3>(opt);
          return refine_d<3>(extents, name, select, opt, sopt, nodes);
        });
      },
      py::arg("shape"), py::arg("select") = py::none(), py::arg("alternative") = "D", py::arg("smooth") = "none", py::arg("pair_offset") = 0,
      py::arg("axes") = py::none(), py::arg("saddle_repair") = true, py::arg("whole_cell") = false, py::arg("nodes") = py::none(),
      py::arg("refinement") = 2, py::arg("threads") = 0,
      "Two-refine a structured grid (refinement=3: three-refine it, 3^D elements per selected cell).\n\n"
      "shape: cells per axis, (nx, ny) or (nx, ny, nz), or a built-in shape's name ('stair', 'fig-1-4', ...)\n"
      "select: a mask of the grid's shape, or a list of --select specs ('box:a:b,c:d,e:f', 'sphere:cx,cy,cz,r')\n"
      "alternative: 'A'..'D' (thesis §3.1); smooth: 'none', 'laplace' or 'optimize'; axes: 1-based pass axes\n"
      "nodes: ((nx+1)(ny+1)(nz+1), D) node coordinates, axis 1 fastest (default unit spacing)\n"
      "threads: optimize's threads, 0: every core (the mesh is the same, bit for bit, for every count)");

  m.def(
      "check",
      [](const py::array_t<double>& points, const py::array_t<std::int64_t>& cells, const std::optional<std::vector<int>>& original, const py::object& select,
         int expect, double tolerance) {
        return one_line_errors([&] {
          if (expect != 2 && expect != 3) throw std::invalid_argument("--expect " + std::to_string(expect) + ": expected 2 (two-refinement) or 3 (three-refinement)");
          const io::ReadMesh mesh = read_arrays(points, cells);
          return mesh.dimension == 2 ? check_d<2>(mesh, original, select, expect, tolerance) : check_d<3>(mesh, original, select, expect, tolerance);
        });
      },
      py::arg("points"), py::arg("cells"), py::arg("original") = py::none(), py::arg("select") = py::none(), py::arg("expect") = 2,
      py::arg("tolerance") = 1e-6,
      "Check a quad or hex mesh as `pillowref check` does (cells in VTK order): a dict with 'violations' (kind, message, elements, nodes),\n"
      "'checks', the element counts per cell; original=(nx, ny[, nz]) and select as refine takes them.");

  m.def(
      "quality",
      [](const py::array_t<double>& points, const py::array_t<std::int64_t>& cells) {
        return one_line_errors([&] {
          const io::ReadMesh mesh = read_arrays(points, cells);
          io::require_finite_points(mesh, "points");
          return mesh.dimension == 2 ? quality_d<2>(mesh) : quality_d<3>(mesh);
        });
      },
      py::arg("points"), py::arg("cells"), "Every quality metric per element (numpy arrays by name) and their 'stats'.");
}
