#pragma once
/// @file quality_report.hpp
/// Per-metric minimum, mean, maximum and histogram over a mesh, and the
/// per-element values as cell data (`--metrics`, `pillowref quality`).
/// Metric definitions: metrics.hpp.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "metrics.hpp"

namespace pillow {

struct HistogramBin {
  double from = 0, to = 0;  ///< [from, to); the last bin is closed
  std::int64_t elements = 0;
};

struct MetricStats {
  Metric metric = Metric::ScaledJacobian;
  double min = 0, mean = 0, max = 0;  ///< over the finite values
  std::int64_t infinite = 0;          ///< values that are +-inf (condition of an inverted element)
  std::vector<HistogramBin> histogram;
};

struct QualityReport {
  std::int64_t elements = 0;
  std::vector<MetricStats> stats;            ///< one per all_metrics entry
  std::vector<std::vector<double>> values;   ///< [metric][element]
};

namespace detail {
/// Bin edges: fixed ranges for the bounded metrics (scaled Jacobians on
/// [-1, 1] in 0.1 steps, shape on [0, 1] in 0.1 steps), the condition number
/// on 1, 1.5, 2, 3, 5, 10, 100, and ten equal bins between the extremes for
/// the Jacobian.
inline std::vector<double> bin_edges(Metric m, double lo, double hi) {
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
}  // namespace detail

/// Quality of the elements with corner points `elements` (Cube<D> order).
template <int D>
QualityReport quality_report(const std::vector<CornerPoints<D>>& elements) {
  QualityReport r;
  r.elements = static_cast<std::int64_t>(elements.size());
  r.values.assign(all_metrics.size(), {});
  for (const CornerPoints<D>& x : elements) {
    const ElementMetrics em = element_metrics<D>(x);
    for (std::size_t k = 0; k < all_metrics.size(); ++k) r.values[k].push_back(metric_value(em, all_metrics[k]));
  }
  for (std::size_t k = 0; k < all_metrics.size(); ++k) {
    MetricStats s;
    s.metric = all_metrics[k];
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0;
    std::int64_t finite = 0;
    for (double v : r.values[k]) {
      if (!std::isfinite(v)) {
        ++s.infinite;
        continue;
      }
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      sum += v;
      ++finite;
    }
    // No finite value (every condition number infinite): say so, not 0.
    const double none = s.infinite ? std::numeric_limits<double>::infinity() : 0;
    s.min = finite ? lo : none;
    s.max = finite ? hi : none;
    s.mean = finite ? sum / static_cast<double>(finite) : none;
    const std::vector<double> edges = detail::bin_edges(s.metric, s.min, s.max);
    for (std::size_t b = 0; b + 1 < edges.size(); ++b) s.histogram.push_back({edges[b], edges[b + 1], 0});
    if (s.metric == Metric::Condition) s.histogram.push_back({edges.back(), std::numeric_limits<double>::infinity(), 0});
    for (double v : r.values[k]) {
      if (!std::isfinite(v)) continue;
      std::size_t b = 0;
      while (b + 1 < s.histogram.size() && !(v < s.histogram[b].to)) ++b;
      if (v < s.histogram.front().from) b = 0;
      ++s.histogram[b].elements;
    }
    r.stats.push_back(s);
  }
  return r;
}

inline nlohmann::ordered_json to_json(const QualityReport& r) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const MetricStats& s : r.stats) {
    nlohmann::ordered_json h = nlohmann::ordered_json::array();
    for (const HistogramBin& b : s.histogram)
      h.push_back({{"from", b.from}, {"to", std::isfinite(b.to) ? nlohmann::ordered_json(b.to) : nlohmann::ordered_json("inf")}, {"elements", b.elements}});
    j[std::string(metric_name(s.metric))] = {{"min", s.min}, {"mean", s.mean}, {"max", s.max}, {"infinite", s.infinite}, {"histogram", h}};
  }
  return j;
}

/// One block per metric: min, mean, max, then the non-empty histogram bins.
inline std::string to_table(const QualityReport& r) {
  std::ostringstream o;
  o << "  " << std::left << std::setw(26) << "metric" << std::right << std::setw(11) << "min" << std::setw(11) << "mean" << std::setw(11) << "max"
    << "   histogram [from,to): elements\n";
  for (const MetricStats& s : r.stats) {
    o << "  " << std::left << std::setw(26) << metric_name(s.metric) << std::right << std::setprecision(4) << std::fixed << std::setw(11) << s.min
      << std::setw(11) << s.mean << std::setw(11) << s.max << "   ";
    bool first = true;
    for (const HistogramBin& b : s.histogram)
      if (b.elements) {
        o << (first ? "" : ", ") << std::setprecision(s.metric == Metric::Jacobian ? 3 : 1) << "[" << b.from << "," << b.to << "): " << b.elements;
        first = false;
      }
    if (s.infinite) o << (first ? "" : ", ") << "inf: " << s.infinite;
    o << "\n";
  }
  return o.str();
}

}  // namespace pillow
