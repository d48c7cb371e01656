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
#include <nlohmann/json_fwd.hpp>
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
  std::vector<MetricStats> stats;           ///< one per all_metrics entry
  std::vector<std::vector<double>> values;  ///< [metric][element]
};

namespace detail {
/// Bin edges: fixed ranges for the bounded metrics (scaled Jacobians on
/// [-1, 1] in 0.1 steps, shape on [0, 1] in 0.1 steps), the condition number
/// on 1, 1.5, 2, 3, 5, 10, 100, and ten equal bins between the extremes for
/// the Jacobian.
std::vector<double> bin_edges(Metric m, double lo, double hi);
}  // namespace detail

/// Quality of the elements with corner points `elements` (Cube<D> order).
template <int D>
QualityReport quality_report(const std::vector<CornerPoints<D>>& elements);

nlohmann::ordered_json to_json(const QualityReport& r);
/// The report as JSON text, 2-space indent, ending in a newline (`quality --json`).
std::string quality_json(const QualityReport& r);

/// One block per metric: min, mean, max, then the non-empty histogram bins.
std::string to_table(const QualityReport& r);

extern template QualityReport quality_report<2>(const std::vector<CornerPoints<2>>& elements);
extern template QualityReport quality_report<3>(const std::vector<CornerPoints<3>>& elements);

}  // namespace pillow
