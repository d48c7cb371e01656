/// @file quality_report.cpp
/// The quality report as JSON and as a table (quality_report.hpp).

#include <nlohmann/json.hpp>

#include "quality_report.hpp"

namespace pillow {

std::vector<double> detail::bin_edges(Metric m, double lo, double hi) {
  std::vector<double> e;
  switch (m) {
    case Metric::ScaledJacobian:
    case Metric::VerdictScaledJacobian:
      for (int k = 0; k <= 20; ++k) e.push_back(-1 + 0.1 * k);
      break;
    case Metric::Shape:
      for (int k = 0; k <= 10; ++k) e.push_back(0.1 * k);
      break;
    case Metric::Condition:
      e = {1, 1.5, 2, 3, 5, 10, 100};
      break;
    case Metric::Jacobian:
      if (!(hi > lo)) hi = lo + 1;
      for (int k = 0; k <= 10; ++k) e.push_back(lo + (hi - lo) * k / 10);
      break;
  }
  return e;
}

nlohmann::ordered_json to_json(const QualityReport& r) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const MetricStats& s : r.stats) {
    nlohmann::ordered_json h = nlohmann::ordered_json::array();
    for (const HistogramBin& b : s.histogram)
      h.push_back({{"from", b.from},
                   {"to", std::isfinite(b.to) ? nlohmann::ordered_json(b.to) : nlohmann::ordered_json("inf")},
                   {"elements", b.elements}});
    j[std::string(metric_name(s.metric))] = {
        {"min", s.min}, {"mean", s.mean}, {"max", s.max}, {"infinite", s.infinite}, {"histogram", h}};
  }
  return j;
}

std::string to_table(const QualityReport& r) {
  std::ostringstream o;
  o << "  " << std::left << std::setw(26) << "metric" << std::right << std::setw(11) << "min" << std::setw(11) << "mean"
    << std::setw(11) << "max"
    << "   histogram [from,to): elements\n";
  for (const MetricStats& s : r.stats) {
    o << "  " << std::left << std::setw(26) << metric_name(s.metric) << std::right << std::setprecision(4) << std::fixed
      << std::setw(11) << s.min << std::setw(11) << s.mean << std::setw(11) << s.max << "   ";
    bool first = true;
    for (const HistogramBin& b : s.histogram)
      if (b.elements) {
        o << (first ? "" : ", ") << std::setprecision(s.metric == Metric::Jacobian ? 3 : 1) << "[" << b.from << ","
          << b.to << "): " << b.elements;
        first = false;
      }
    if (s.infinite) o << (first ? "" : ", ") << "inf: " << s.infinite;
    o << "\n";
  }
  return o.str();
}

std::string quality_json(const QualityReport& r) { return to_json(r).dump(2) + "\n"; }

}  // namespace pillow
