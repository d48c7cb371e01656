#pragma once
/// @file conformance_cases.hpp
/// The cases of the conformance kit (`pillowref suite`, issue 18): each a
/// grid, a selection and the options of one two-refinement, chosen to cover
/// what an implementation of the thesis can get wrong: the Table 3-1 shapes
/// under every Alternative (thesis §3.1, Table 3-1), the 2D figures of Ch. 1,
/// regions on the domain boundary and in its corners (SPEC §3), other pass
/// orders and pair offsets, one-layer pairs, saddles and manifold repairs
/// (SPEC §3), cells that touch only along an edge or at a node, scattered
/// and random cells, and curvilinear grids.

#include <string>
#include <vector>

#include "refine_command.hpp"

namespace pillow::app {

/// How a case's grid nodes are made: unit spacing, or written by the suite
/// into the case's nodes.txt.
enum class CaseNodes { Uniform, Warped, Shell };

struct ConformanceCase {
  std::string name;         ///< the case's folder in the kit
  std::string description;  ///< one sentence: what it exercises
  int dimension = 3;
  bool smoke = false;       ///< also in `--level smoke`
  RefineRequest request;    ///< grid or shape, selection and options (smoothing is always off in the kit)
  CaseNodes nodes = CaseNodes::Uniform;
};

/// Every case of `--level full`, in the kit's order (2D first).
const std::vector<ConformanceCase>& conformance_cases();

/// The node file of a generated grid: "x y [z]" a line, axis 1 fastest (the
/// format of `refine --nodes`). Warped: every node moved by a smooth sine
/// field of amplitude 0.2 cell; Shell: a quarter annulus (2D) or a quarter
/// cylindrical shell (3D, axis 3 along the cylinder), radii 4 to 4 + n1/2,
/// axis 1 radial and axis 2 around.
/// @param grid  cells per axis (2 or 3 extents)
std::string generated_nodes(CaseNodes kind, const std::vector<int>& grid);

}  // namespace pillow::app
