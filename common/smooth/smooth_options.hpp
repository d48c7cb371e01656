#pragma once
/// @file smooth_options.hpp
/// Options of the smoothers (`--smooth`, `--smooth-iterations`,
/// `--smooth-tolerance`, `--smooth-scope`, `--smooth-objective`).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "smoothing_problem.hpp"

namespace pillow {

enum class SmoothMethod { None, Laplace, Optimize };
/// What `--smooth optimize` minimises at each node.
enum class SmoothObjective {
  MinScaledJacobian,  ///< maximise the minimum scaled Jacobian (through sum (1/q)^16)
  InverseMeanRatio,   ///< minimise the sum of the corners' inverse mean ratios (Knupp 2000)
  Condition,          ///< minimise the sum of the corners' condition numbers (Knupp 2000; Cubit's, thesis Table 4-1)
};

struct SmoothOptions {
  SmoothMethod method = SmoothMethod::Optimize;  ///< the default gives the best quality (README, Table 3-1)
  SmoothObjective objective = SmoothObjective::MinScaledJacobian;
  SmoothScope scope = SmoothScope::Created;
  int iterations = 20;  ///< sweeps over the movable nodes at most
  /// laplace: stop when no node moved more than this times the mean over
  /// the movable nodes of their mean edge length, in a sweep; optimize: stop when the minimum scaled Jacobian rose
  /// by less than this over the last 3 sweeps.
  double tolerance = 1e-3;
  int untangle_iterations = 50;
  /// Per node of the mesh, 1 for a node that stays where it is whatever the scope (a nested level's
  /// nodes on its Ω_URZ's boundary, app/nested_refine.hpp); empty: none.
  std::vector<char> fixed_nodes;
  /// Threads for optimize's sweeps (1: one; resolve_threads() turns a request of 0 into every core). Nodes that
  /// share no element move at once, and the ones that do in the sweep's order (numerics/conflict_order.hpp): the
  /// output is the same, bit for bit, for every count.
  int threads = 1;
};

/// The options' names on the command line and in reports, one table per
/// enum (smooth_options.cpp): to_string() gives a value's name, the parse
/// functions the value of a name, the names functions every name in order.
std::string_view to_string(SmoothMethod m);
std::string_view to_string(SmoothScope s);
std::string_view to_string(SmoothObjective o);
std::optional<SmoothMethod> parse_smooth_method(std::string_view s);
std::optional<SmoothScope> parse_smooth_scope(std::string_view s);
std::optional<SmoothObjective> parse_smooth_objective(std::string_view s);
std::vector<std::string> smooth_method_names();
std::vector<std::string> smooth_scope_names();
std::vector<std::string> smooth_objective_names();

}  // namespace pillow
