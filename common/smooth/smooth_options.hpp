#pragma once
/// @file smooth_options.hpp
/// Options of the smoothers (`--smooth`, `--smooth-iterations`,
/// `--smooth-tolerance`, `--smooth-scope`, `--smooth-objective`).

#include <optional>
#include <string>

#include "smoothing_problem.hpp"

namespace pillow {

enum class SmoothMethod { None, Laplace, Optimize };
/// What `--smooth optimize` minimises at each node.
enum class SmoothObjective {
  MinScaledJacobian,  ///< maximise the minimum scaled Jacobian (through sum (1/q)^16)
  InverseMeanRatio,   ///< minimise the sum of the corners' inverse mean ratios (Knupp 2000)
};

struct SmoothOptions {
  SmoothMethod method = SmoothMethod::Optimize;  ///< the default gives the best quality (README, Table 3-1)
  SmoothObjective objective = SmoothObjective::MinScaledJacobian;
  SmoothScope scope = SmoothScope::Created;
  int iterations = 20;       ///< sweeps over the movable nodes at most
  /// laplace: stop when no node moved more than this times the mean over
  /// the movable nodes of their mean edge length, in a sweep; optimize: stop when the minimum scaled Jacobian rose
  /// by less than this over the last 3 sweeps.
  double tolerance = 1e-3;
  int untangle_iterations = 50;
};

std::string_view to_string(SmoothMethod m);
std::optional<SmoothMethod> parse_smooth_method(const std::string& s);

}  // namespace pillow
