#pragma once
/// @file memory_estimate.hpp
/// How much memory a refinement will take, known before it starts (issue
/// 12), from the sizes of the grid and of Ω_URZ: the number of elements the
/// refinement can make, and measured bytes per grid cell and per element
/// (README "Memory" gives the figures and how they were measured).

#include <algorithm>
#include <cstdint>
#include <vector>

#include "cell_window.hpp"
#include "structured_grid.hpp"
#include "uniform_refinement_zone.hpp"

namespace pillow {

/// Cells not in Ω_URZ within `radius` cells (in every axis) of an Ω_URZ
/// cell: the cells a transition zone can reach (two zones under rule C).
/// Work proportional to Ω_URZ's bounding box grown by `radius`.
template <int D>
std::int64_t halo_cells(const UniformRefinementZone<D>& urz, int radius);

/// An upper estimate of the elements two-refinement makes (r = 2; r = 3 for
/// three-refinement): each Ω_URZ cell becomes r^D, and the cells within two
/// of Ω_URZ (the reach of the two transition zones of rule C) r^D more than
/// their one on average. A single
/// transition-zone cell can hold more (the thesis's heaviest 2D cells became
/// 7: §2.2 note), but most of the cells two away hold one; the property tests
/// check the estimate against every random region they refine.
template <int D>
std::int64_t element_estimate(const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz, int refinement = 2);

/// Bytes per grid cell and per element at the peak of `refine` (refinement
/// and every claim check), measured on balls and boxes of 16^3-64^3 grids
/// (README "Memory"), rounded up.
inline constexpr std::uint64_t kBytesPerGridCell = 100;
inline constexpr std::uint64_t kBytesPerElement = 400;
/// Smoothing adds its own copy of the positions and per-node bookkeeping.
inline constexpr std::uint64_t kSmoothingBytesPerElement = 200;
/// The program itself (code, libraries, buffers).
inline constexpr std::uint64_t kBaseBytes = 24u << 20;

/// Peak memory of `pillowref refine` on this grid and zone, bytes.
template <int D>
std::uint64_t refinement_memory_estimate(const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz,
                                         bool smoothing, int refinement = 2);

/// Bytes per cell beyond the window of a refinement on one (refinement_window.hpp): Ω_URZ's flag, the
/// shrink-set history's and halo_cells()' two, a byte each.
inline constexpr std::uint64_t kBytesPerCellBeyondWindow = 4;

/// Peak memory of `pillowref refine` on `window` of the grid, bytes: refinement_memory_estimate() of the window's
/// cells and elements (with `smoothing` as there), and kBytesPerCellBeyondWindow for each other cell.
/// @pre every Ω_URZ cell lies in the window.
template <int D>
std::uint64_t window_memory_estimate(const StructuredGrid<D>& grid, const UniformRefinementZone<D>& urz,
                                     const CellWindow<D>& window, bool smoothing, int refinement = 2);

extern template std::uint64_t window_memory_estimate<2>(const StructuredGrid<2>&, const UniformRefinementZone<2>&,
                                                        const CellWindow<2>&, bool, int);
extern template std::int64_t halo_cells<2>(const UniformRefinementZone<2>& urz, int radius);
extern template std::uint64_t window_memory_estimate<3>(const StructuredGrid<3>&, const UniformRefinementZone<3>&,
                                                        const CellWindow<3>&, bool, int);
extern template std::int64_t halo_cells<3>(const UniformRefinementZone<3>& urz, int radius);
extern template std::int64_t element_estimate<2>(const StructuredGrid<2>& grid, const UniformRefinementZone<2>& urz,
                                                 int refinement);
extern template std::int64_t element_estimate<3>(const StructuredGrid<3>& grid, const UniformRefinementZone<3>& urz,
                                                 int refinement);
extern template std::uint64_t refinement_memory_estimate<2>(const StructuredGrid<2>& grid,
                                                            const UniformRefinementZone<2>& urz, bool smoothing,
                                                            int refinement);
extern template std::uint64_t refinement_memory_estimate<3>(const StructuredGrid<3>& grid,
                                                            const UniformRefinementZone<3>& urz, bool smoothing,
                                                            int refinement);

}  // namespace pillow
