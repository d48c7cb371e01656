/// @file quality_command.cpp
/// pillowref quality (quality_command.hpp).

#include "quality_command.hpp"

namespace pillow::app {

int run_quality(const QualityRequest& q, std::ostream& out) {
  const io::ReadMesh m = read_input_mesh(q.mesh, q.max_memory, q.allow_special_files);
  io::require_only_cubes(m, q.mesh);
  io::require_finite_points(m, q.mesh);
  return m.dimension == 2 ? run_quality_d<2>(q, m, out) : run_quality_d<3>(q, m, out);
}

}  // namespace pillow::app
