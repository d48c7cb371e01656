/// @file report.cpp
/// Claim names and numbers in messages (report.hpp).

#include "report.hpp"

namespace pillow::check {

std::string_view claim_name(Claim c) {
  switch (c) {
    case Claim::AllCubes:
      return "C1-all-quad-hex";
    case Claim::Conformal:
      return "C2-conformal";
    case Claim::PairingRule:
      return "C3-pairing-rule";
    case Claim::ElementCounts:
      return "C4-element-counts";
    case Claim::PositiveJacobians:
      return "C5-positive-jacobians";
    case Claim::GeometryPreserved:
      return "C6-geometry-preserved";
    case Claim::Deterministic:
      return "C7-deterministic";
    case Claim::SmoothingKeptDomainAndQuality:
      return "S1-smoothing-kept-domain-and-quality";
    case Claim::PositiveJacobiansAfterSmoothing:
      return "C5-positive-jacobians-after-smoothing";
    case Claim::InputGridOriented:
      return "input-grid-oriented";
    case Claim::ExternalCheck:
      return "pillowref-check";
    case Claim::NestedElementCounts:
      return "C4-nested-element-counts";
  }
  return "?";
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace pillow::check
