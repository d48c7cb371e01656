/// @file refine_command.cpp
/// The refine command's options (refine_command.hpp).

#include "refine_command.hpp"

namespace pillow::app {

SmoothOptions smooth_options(const RefineRequest& q) {
  SmoothOptions o;
  const auto m = parse_smooth_method(q.smooth);
  if (!m) throw std::invalid_argument("--smooth " + q.smooth + ": expected none, laplace or optimize");
  o.method = *m;
  if (q.smooth_scope.empty()) o.scope = o.method == SmoothMethod::Laplace ? SmoothScope::Created : SmoothScope::All;
  else if (q.smooth_scope == "created") o.scope = SmoothScope::Created;
  else if (q.smooth_scope == "all") o.scope = SmoothScope::All;
  else throw std::invalid_argument("--smooth-scope " + q.smooth_scope + ": expected created or all");
  if (q.smooth_objective == "min-sj") o.objective = SmoothObjective::MinScaledJacobian;
  else if (q.smooth_objective == "mean-ratio") o.objective = SmoothObjective::InverseMeanRatio;
  else throw std::invalid_argument("--smooth-objective " + q.smooth_objective + ": expected min-sj or mean-ratio");
  if (q.smooth_iterations < 0 || q.smooth_iterations > 100000) throw std::invalid_argument("--smooth-iterations must be between 0 and 100000");
  if (!(q.smooth_tolerance >= 0)) throw std::invalid_argument("--smooth-tolerance must be a non-negative number");
  o.iterations = q.smooth_iterations;
  o.tolerance = q.smooth_tolerance;
  return o;
}

}  // namespace pillow::app
