/// @file check_command.cpp
/// pillowref check (check_command.hpp).

#include "check_command.hpp"

namespace pillow::app {

check::MeshCheckReport check_report(const CheckRequest& q) {
  if (q.expect != 2 && q.expect != 3)
    throw std::invalid_argument("--expect " + std::to_string(q.expect) +
                                ": expected 2 (two-refinement) or 3 (three-refinement)");
  if (!(q.options.tolerance > 0 && q.options.tolerance <= 0.1) ||
      !(q.options.volume_tolerance > 0 && q.options.volume_tolerance <= 0.1))
    throw std::invalid_argument(
        "--tolerance and --volume-tolerance must be positive and at most 0.1 (they are relative)");
  const io::ReadMesh m = read_input_mesh(q.mesh, q.max_memory, q.allow_special_files);
  return m.dimension == 2 ? check_report_d<2>(q, m) : check_report_d<3>(q, m);
}

int run_check(const CheckRequest& q, std::ostream& out) {
  const check::MeshCheckReport r = check_report(q);
  out << check::to_text(r, q.listed);
  return r.ok() ? 0 : 3;
}

}  // namespace pillow::app
