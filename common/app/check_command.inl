#pragma once
/// @file check_command.inl
/// Bodies of check_command.hpp.

#include "check_command.hpp"

namespace pillow::app {

template <int D>
std::vector<char> original_selection(const CheckRequest& q, const io::ReadMesh& o, const check::CubeMesh<D>& om) {
  const std::size_t n = om.elements.size();
  std::vector<char> sel(n, 0);
  bool any = false;
  auto set = [&](long k, bool on, const std::string& what) {
    if (k < 0 || static_cast<std::size_t>(k) >= n)
      throw std::invalid_argument(what + ": cell " + std::to_string(k) + " is outside 0.." + std::to_string(n - 1) +
                                  " (positions in " + q.original + ")");
    sel[static_cast<std::size_t>(k)] = on;
  };
  auto apply = [&](const std::string& spec, bool on) {
    const std::string where = (on ? "--select " : "--unselect ") + io::printable(spec, 80);  // for messages
    any = true;
    if (spec.rfind("cells:", 0) == 0) {
      for (const auto& part : split(spec.substr(6), ',')) {
        const auto r = split(part, '-');
        if (r.size() == 1)
          set(parse_integer(r[0], where), on, where);
        else if (r.size() == 2) {
          const long a = parse_integer(r[0], where), e = parse_integer(r[1], where);
          if (a > e) throw std::invalid_argument(where + ": range " + io::printable(part, 40) + " runs backwards");
          set(a, on, where);
          set(e, on, where);
          for (long k = a; k <= e; ++k) set(k, on, where);
        } else
          throw std::invalid_argument(where + ": " + io::excerpt(part) + " is not a cell or a range a-b");
      }
    } else if (spec.rfind("sphere:", 0) == 0) {
      const auto v = split(spec.substr(7), ',');
      if (static_cast<int>(v.size()) != D + 1)
        throw std::invalid_argument(where + ": a " + std::to_string(D) + "D sphere needs " + std::to_string(D) +
                                    " centre coordinates and a radius");
      Point<D> c;
      for (int d = 0; d < D; ++d) c[d] = parse_real(v[d], where);
      const double rad = parse_real(v[D], where);
      for (std::size_t k = 0; k < n; ++k) {
        Point<D> m = Point<D>::Zero();
        for (const auto& p : om.corners(k)) m += p / static_cast<double>(Cube<D>::corners);
        if ((m - c).norm() < rad) sel[k] = on;
      }
    } else {
      throw std::invalid_argument(where + ": with --original, select cells:LIST or sphere:...");
    }
  };
  for (const auto& s : q.region.select) apply(s, true);
  for (const auto& f : q.region.select_files)
    for_each_data_line(f, "cell file", [&](const std::vector<std::string>& tok, const std::string& where) {
      if (tok.size() != 1) throw std::invalid_argument(where + ": expected one cell position");
      any = true;
      set(parse_integer(tok[0], where), true, where);
    });
  for (const auto& s : q.region.unselect) apply(s, false);
  if (!any)
    if (const auto it = o.cell_data.find("in_urz"); it != o.cell_data.end()) {
      for (std::size_t k = 0; k < n; ++k) sel[k] = it->second[k] != 0;
      any = true;
    }
  if (!any) return {};
  if (std::find(sel.begin(), sel.end(), 1) == sel.end())
    throw std::invalid_argument("check: the selection is empty (no cell of " + q.original + " is selected)");
  return sel;
}

template <int D>
check::MeshCheckReport check_report_d(const CheckRequest& q, const io::ReadMesh& m) {
  std::optional<check::OriginalDomain<D>> domain;
  if (!q.original.empty()) {
    if (!q.region.grid.empty() || !q.region.shape.empty())
      throw std::invalid_argument("check: give --original or --grid/--shape, not both");
    const io::ReadMesh o = read_input_mesh(q.original, q.max_memory, q.allow_special_files);
    io::require_only_cubes(o, q.original);
    if (o.dimension != D)
      throw std::invalid_argument(q.original + ": the original is " + std::to_string(o.dimension) + "D, the mesh " +
                                  std::to_string(D) + "D");
    const auto om = check::cube_mesh<D>(o);
    domain = check::original_from_mesh<D>(om, original_selection<D>(q, o, om),
                                          q.options.tolerance * check::median_edge_length<D>(om), q.original);
  } else if (!q.region.grid.empty() || !q.region.shape.empty()) {
    auto [grid, zone] = build_problem<D>(q.region, false);
    const bool asked = !q.region.select.empty() || !q.region.select_files.empty() || !q.region.shape.empty();
    if (asked && zone.empty())
      throw std::invalid_argument("check: the selection is empty (no cell of the grid is selected)");
    const bool selected = !zone.empty();
    domain = check::original_from_grid<D>(grid, selected ? &zone : nullptr);
  } else if (!q.region.select.empty() || !q.region.select_files.empty()) {
    throw std::invalid_argument("check: --select needs the original: give --grid, --shape or --original");
  }
  check::MeshCheckOptions opt = q.options;
  opt.expect = q.expect;
  std::unique_ptr<io::OutputFile> json_file = q.json.empty() ? nullptr : std::make_unique<io::OutputFile>(q.json);
  const check::MeshCheckReport r =
      in_phase("checking " + q.mesh, [&] { return check::check_mesh<D>(m, q.mesh, domain, opt); });
  if (json_file) {
    json_file->stream() << check::report_json(r);
    io::commit_together({json_file.get()});
  }
  return r;
}

}  // namespace pillow::app
