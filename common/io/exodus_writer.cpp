/// @file exodus_writer.cpp
/// The Exodus II writer of exodus_writer.hpp, on Debian's libexodusii
/// (Exodus II API 6: ex_create, ex_put_init, ex_put_coord, ex_put_elem_block,
/// ex_put_elem_conn, ex_put_variable_param/names, ex_put_time, ex_put_var).
/// The file is written to the temporary the caller names (OutputFile's named
/// temporary beside the target), which the caller renames into place.

#include "exodus_writer.hpp"

#include <exodusII.h>

#include <cmath>
#include <stdexcept>

namespace pillow::io {

bool exodus_available() { return true; }

void write_exodus_file(const std::string& path, const std::string& tmp, int dimension, const std::vector<double>& xyz,
                       const std::vector<int>& connectivity, const CellFields& fields) {
  int cpu = sizeof(double), io = sizeof(double);
  const int id = ex_create(tmp.c_str(), EX_CLOBBER, &cpu, &io);
  if (id < 0) throw std::runtime_error(path + ": Exodus II cannot create the file");
  auto check = [&](int rc, const char* what) {
    if (rc < 0) {
      ex_close(id);
      throw std::runtime_error(path + ": Exodus II " + what + " failed");
    }
  };
  const auto nodes = static_cast<int64_t>(xyz.size() / 3);
  const int corners = 1 << dimension;
  const auto elements = static_cast<int64_t>(connectivity.size() / static_cast<std::size_t>(corners));
  check(ex_put_init(id, "pillowref two-refinement by pillowing", dimension, nodes, elements, 1, 0, 0), "ex_put_init");
  std::vector<double> x(static_cast<std::size_t>(nodes)), y(x.size()), z(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = xyz[3 * k];
    y[k] = xyz[3 * k + 1];
    z[k] = xyz[3 * k + 2];
  }
  check(ex_put_coord(id, x.data(), y.data(), dimension == 3 ? z.data() : nullptr), "ex_put_coord");
  check(ex_put_elem_block(id, 1, dimension == 2 ? "QUAD4" : "HEX8", elements, corners, 0), "ex_put_elem_block");
  check(ex_put_elem_conn(id, 1, connectivity.data()), "ex_put_elem_conn");
  if (!fields.empty()) {
    check(ex_put_variable_param(id, EX_ELEM_BLOCK, static_cast<int>(fields.size())), "ex_put_variable_param");
    std::vector<std::string> names;
    std::vector<char*> ptrs;
    for (const auto& f : fields) names.push_back(f.name);
    for (auto& n : names) ptrs.push_back(n.data());
    check(ex_put_variable_names(id, EX_ELEM_BLOCK, static_cast<int>(fields.size()), ptrs.data()),
          "ex_put_variable_names");
    const double time = 0;
    check(ex_put_time(id, 1, &time), "ex_put_time");
    for (std::size_t k = 0; k < fields.size(); ++k) {
      std::vector<double> v = fields[k].values;
      for (double& a : v)
        if (std::isinf(a)) a = a > 0 ? 1e30 : -1e30;
      check(ex_put_var(id, 1, EX_ELEM_BLOCK, static_cast<int>(k) + 1, 1, elements, v.data()), "ex_put_var");
    }
  }
  if (ex_close(id) < 0) throw std::runtime_error(path + ": Exodus II could not finish the file");
}

}  // namespace pillow::io
