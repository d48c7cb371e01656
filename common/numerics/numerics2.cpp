/// @file numerics2.cpp
/// The numerics layer compiled for D = 2.

#include "direction_cone.inl"
#include "multilinear.inl"

namespace pillow {

template ConeCentre<2> cone_centre<2>(const std::vector<Point<2>>&, unsigned);
template bool cone_margin_below<2>(const std::vector<Point<2>>&, unsigned, double);
template double element_measure<2>(const CornerPoints<2>&);
template std::optional<Point<2>> reference_coordinates<2>(const CornerPoints<2>&, const Point<2>&, double);
template bool inside_element<2>(const CornerPoints<2>&, const Point<2>&, double, double);

}  // namespace pillow
