/// @file metrics.cpp
/// The metrics by name (metrics.hpp).

#include "metrics.hpp"

namespace pillow {

std::string_view metric_name(Metric m) {
  switch (m) {
    case Metric::ScaledJacobian:
      return "scaled_jacobian";
    case Metric::VerdictScaledJacobian:
      return "verdict_scaled_jacobian";
    case Metric::Jacobian:
      return "jacobian";
    case Metric::Shape:
      return "shape";
    case Metric::Condition:
      return "condition";
  }
  return "?";
}

double metric_value(const ElementMetrics& e, Metric m) {
  switch (m) {
    case Metric::ScaledJacobian:
      return e.scaled_jacobian;
    case Metric::VerdictScaledJacobian:
      return e.verdict_scaled_jacobian;
    case Metric::Jacobian:
      return e.jacobian;
    case Metric::Shape:
      return e.shape;
    case Metric::Condition:
      return e.condition;
  }
  return 0;
}

}  // namespace pillow
