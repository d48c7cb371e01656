/// @file smooth_options.cpp
/// The smoothing options by name (smooth_options.hpp): one table per enum.

#include "smooth_options.hpp"

#include <array>
#include <utility>

namespace pillow {

namespace {
constexpr std::array<std::pair<SmoothMethod, std::string_view>, 3> kMethods{
    {{SmoothMethod::None, "none"}, {SmoothMethod::Laplace, "laplace"}, {SmoothMethod::Optimize, "optimize"}}};
constexpr std::array<std::pair<SmoothScope, std::string_view>, 2> kScopes{
    {{SmoothScope::Created, "created"}, {SmoothScope::All, "all"}}};
constexpr std::array<std::pair<SmoothObjective, std::string_view>, 3> kObjectives{
    {{SmoothObjective::MinScaledJacobian, "min-sj"},
     {SmoothObjective::InverseMeanRatio, "mean-ratio"},
     {SmoothObjective::Condition, "condition"}}};

template <class Table, class E>
std::string_view name_in(const Table& t, E e) {
  for (const auto& [v, n] : t)
    if (v == e) return n;
  return "?";
}
template <class Table>
auto value_in(const Table& t, std::string_view s) -> std::optional<typename Table::value_type::first_type> {
  for (const auto& [v, n] : t)
    if (n == s) return v;
  return std::nullopt;
}
template <class Table>
std::vector<std::string> names_in(const Table& t) {
  std::vector<std::string> out;
  for (const auto& entry : t) out.emplace_back(entry.second);
  return out;
}
}  // namespace

std::string_view to_string(SmoothMethod m) { return name_in(kMethods, m); }
std::string_view to_string(SmoothScope s) { return name_in(kScopes, s); }
std::string_view to_string(SmoothObjective o) { return name_in(kObjectives, o); }
std::optional<SmoothMethod> parse_smooth_method(std::string_view s) { return value_in(kMethods, s); }
std::optional<SmoothScope> parse_smooth_scope(std::string_view s) { return value_in(kScopes, s); }
std::optional<SmoothObjective> parse_smooth_objective(std::string_view s) { return value_in(kObjectives, s); }
std::vector<std::string> smooth_method_names() { return names_in(kMethods); }
std::vector<std::string> smooth_scope_names() { return names_in(kScopes); }
std::vector<std::string> smooth_objective_names() { return names_in(kObjectives); }

}  // namespace pillow
