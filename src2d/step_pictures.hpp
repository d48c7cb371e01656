#pragma once
/// @file step_pictures.hpp
/// The 2D algorithm drawn step by step, as the thesis's Figs. 2-2 to 2-11 do:
/// the grid with Ω_URZ shaded, then for each processed slice pair its shrink
/// set S highlighted and the mesh after its pillow, then the final mesh with
/// each transition-zone element coloured by how many elements its original
/// cell became (thesis §2.2, "Note on number of hexes refined"). One SVG
/// polygon per element (corners 0, 1, 3, 2 of Cube<2>: counter-clockwise).

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "../common/io/svg.hpp"
#include "../common/kernel/mesh.hpp"
#include "../common/kernel/uniform_refinement_zone.hpp"

namespace pillow {

/// Fill colours of the pictures.
namespace palette {
inline const char* plain = "#ffffff";
inline const char* urz = "#9ecae1";         ///< elements of Ω_URZ cells
inline const char* shrink_set = "#fdae6b";  ///< the shrink set S being selected
inline const char* created = "#a1d99b";     ///< elements the last pillow made
/// Transition-zone cells by the number of elements they became (2, 3, ...).
std::string by_count(std::size_t n);
}  // namespace palette

/// One legend entry: a colour and what it means.
struct LegendEntry {
  std::string fill, label;
};

/// The SVG of a 2D mesh, element e filled with fills[e].
/// @param fills    one colour per element.
/// @param caption  lines drawn under the title.
/// @post the document holds exactly mesh.element_count() polygons; the root
///       carries data-elements="N".
std::string mesh_svg(const Mesh<2>& mesh, const std::vector<std::string>& fills, const std::string& title,
                     const std::vector<std::string>& caption, const std::vector<LegendEntry>& legend);

/// The same for any quad mesh given as points and elements (internal corner order).
std::string mesh_svg(const std::vector<Point<2>>& points, const std::vector<std::array<NodeId, 4>>& elements,
                     const std::vector<std::string>& fills, const std::string& title,
                     const std::vector<std::string>& caption, const std::vector<LegendEntry>& legend);

/// Fills: Ω_URZ elements, the rest plain, `highlight` (sorted) in `colour`.
std::vector<std::string> role_fills(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz,
                                    const std::vector<ElementId>& highlight, const char* colour);

/// Fills of the final mesh: Ω_URZ elements, and every other element by the
/// number of elements its original cell became; with the legend entries.
std::vector<std::string> count_fills(const Mesh<2>& mesh, const UniformRefinementZone<2>& urz,
                                     std::vector<LegendEntry>& legend);

}  // namespace pillow
