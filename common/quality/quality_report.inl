#pragma once
/// @file quality_report.inl
/// Body of quality_report() (quality_report.hpp).

#include "quality_report.hpp"

namespace pillow {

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
    if (s.metric == Metric::Condition)
      s.histogram.push_back({edges.back(), std::numeric_limits<double>::infinity(), 0});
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

}  // namespace pillow
