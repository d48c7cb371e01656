/// @file numerics3.cpp
/// The numerics layer compiled for D = 3.

#include "direction_cone.inl"
#include "multilinear.inl"

namespace pillow {

template ConeCentre<3> cone_centre<3>(const std::vector<Point<3>>&, unsigned);
template bool cone_margin_below<3>(const std::vector<Point<3>>&, unsigned, double);
template double element_measure<3>(const CornerPoints<3>&);
template std::optional<Point<3>> reference_coordinates<3>(const CornerPoints<3>&, const Point<3>&, double);
template bool inside_element<3>(const CornerPoints<3>&, const Point<3>&, double, double);

}  // namespace pillow
