/// @file refine_command.cpp
/// The refine command's options (refine_command.hpp).

#include "refine_command.hpp"

#include "../numerics/conflict_order.hpp"

namespace pillow::app {

SmoothOptions smooth_options(const RefineRequest& q) {
  SmoothOptions o;
  o.method = q.smooth;
  o.scope = q.smooth_scope.value_or(o.method == SmoothMethod::Laplace ? SmoothScope::Created : SmoothScope::All);
  o.objective = q.smooth_objective;
  if (q.smooth_iterations < 0 || q.smooth_iterations > 100000)
    throw std::invalid_argument("--smooth-iterations must be between 0 and 100000");
  if (!(q.smooth_tolerance >= 0)) throw std::invalid_argument("--smooth-tolerance must be a non-negative number");
  o.iterations = q.smooth_iterations;
  o.tolerance = q.smooth_tolerance;
  o.threads = resolve_threads(q.threads);
  return o;
}

io::Encoding output_encoding(const RefineRequest& q) {
  if (!q.zlib) return q.binary ? io::Encoding::Binary : io::Encoding::Ascii;
  if (!q.output.empty() && io::output_format(q.output) != io::MeshFormat::Vtu)
    throw std::invalid_argument("--zlib compresses .vtu files only, not " + q.output);
  return io::Encoding::Zlib;
}

}  // namespace pillow::app
