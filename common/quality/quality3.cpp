/// @file quality3.cpp
/// The quality layer compiled for D = 3.

#include "metrics.inl"
#include "quality_report.inl"

namespace pillow {

template ElementMetrics element_metrics<3>(const CornerPoints<3>& x);
template QualityReport quality_report<3>(const std::vector<CornerPoints<3>>& elements);

}  // namespace pillow
