#pragma once
/// @file cutaway.hpp
/// 3D cut-away pictures of a hex mesh, as the thesis's Figs. 4-3 to 4-6 show
/// refined models: the elements on one side of a cutting plane (by element
/// centroid), their boundary faces drawn back to front (painter's algorithm)
/// in an orthographic view, back faces culled, with Lambert shading, coloured
/// by scaled Jacobian or by zone. One SVG polygon per face drawn.

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/io/mesh_reader.hpp"
#include "../common/io/svg.hpp"
#include "../common/numerics/cube.hpp"
#include "../common/quality/metrics.hpp"

namespace pillow {

/// Keep the elements whose centroid satisfies `axis op value`.
struct CutPlane {
  int axis = 0;       ///< 0, 1, 2 for x, y, z
  bool below = true;  ///< keep centroid < value (else > value)
  double value = 0;
};

/// Parse "x<6", "y>2.5", "z<=1" (<= and >= mean the same as < and > for centroids).
CutPlane parse_cut(const std::string& text);

enum class CutawayColour { Quality, Zone, Level };

struct CutawayOptions {
  std::optional<CutPlane> cut;
  CutawayColour colour = CutawayColour::Quality;
  double azimuth_degrees = 35, elevation_degrees = 25;
};

struct CutawayResult {
  std::string svg;
  std::size_t elements_kept = 0, faces_drawn = 0;
};

/// Draw the cut-away of hex mesh `m`.
/// @pre m.dimension == 3; for CutawayColour::Zone, cell data in_urz (and
///      original_cell or created_pass) as pillowref refine writes them.
CutawayResult cutaway_svg(const io::ReadMesh& m, const CutawayOptions& opt, const std::string& title);

}  // namespace pillow
