/// @file quality2.cpp
/// The quality layer compiled for D = 2.

#include "metrics.inl"
#include "quality_report.inl"

namespace pillow {

template ElementMetrics element_metrics<2>(const CornerPoints<2>& x);
template QualityReport quality_report<2>(const std::vector<CornerPoints<2>>& elements);

}  // namespace pillow
