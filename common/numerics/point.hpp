#pragma once
/// @file point.hpp
/// Points and integer indices of D-space, the vocabulary of every layer
/// above: a Point<D> is a position (parametric or physical), an Index<D> a
/// cell or node index of a structured grid.

#include <Eigen/Core>
#include <array>

namespace pillow {

template <int D>
using Point = Eigen::Matrix<double, D, 1>;

template <int D>
using Index = std::array<int, D>;

}  // namespace pillow
