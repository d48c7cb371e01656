#pragma once
/// @file adapt_command.hpp
/// `pillowref adapt`: an overlay grid adapted to a geometry by nested
/// two-refinement (the use the thesis was written for, Ch. 1; README
/// "Adapting an overlay grid"). Level l's region is every cell of level l's
/// grid that the geometry's surface passes within (geometry/solid.hpp,
/// cut_by_surface()), widened so that the next level's nests in it
/// (nesting_margin()), and the finest level's is the cut cells alone.

#include <ostream>
#include <string>
#include <vector>

#include "../geometry/solid.hpp"
#include "../kernel/uniform_refinement_zone.hpp"
#include "refine_command.hpp"

namespace pillow::app {

struct AdaptRequest {
  RefineRequest base;                 ///< grid, nodes, Alternative, smoothing and outputs, as refine takes them
  std::vector<std::string> geometry;  ///< --geometry, repeatable: their union
  int levels = 2;                     ///< --levels
  bool keep_inside = false;           ///< --keep inside: only the elements whose centroid is inside
};

/// Cells of `grid` the surface passes within, among `candidates` (all cells when null).
template <int D>
UniformRefinementZone<D> surface_cells(const StructuredGrid<D>& grid, const geometry::Solid& solid,
                                       const UniformRefinementZone<D>* candidates);

/// Cells within Chebyshev distance `radius` of a cell of `zone` (the domain clips it).
template <int D>
UniformRefinementZone<D> dilated(const UniformRefinementZone<D>& zone, int radius);

/// Widening of each level's cut cells, level 1 first: the finest level's is 0, and level l's is
/// ceil((w_{l+1} + margin) / 2), so that level l+1's widened cells keep `margin` cells inside level l's.
std::vector<int> adapt_widening(int levels, int margin);

/// Run `adapt` for dimension D. @return 0 when every claim holds, 3 otherwise.
template <int D>
int run_adapt(const AdaptRequest& q, std::ostream& out, std::ostream& err);

extern template UniformRefinementZone<2> surface_cells<2>(const StructuredGrid<2>&, const geometry::Solid&,
                                                         const UniformRefinementZone<2>*);
extern template UniformRefinementZone<3> surface_cells<3>(const StructuredGrid<3>&, const geometry::Solid&,
                                                         const UniformRefinementZone<3>*);
extern template UniformRefinementZone<2> dilated<2>(const UniformRefinementZone<2>&, int);
extern template UniformRefinementZone<3> dilated<3>(const UniformRefinementZone<3>&, int);
extern template int run_adapt<2>(const AdaptRequest&, std::ostream&, std::ostream&);
extern template int run_adapt<3>(const AdaptRequest&, std::ostream&, std::ostream&);

}  // namespace pillow::app
