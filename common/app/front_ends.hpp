#pragma once
/// @file front_ends.hpp
/// The commands only one dimension has, declared here and defined by the
/// dimension front ends above this layer (the command line calls them; the
/// linker joins them): `demo2d` in src2d/demo2d.cpp, `render` and `table`
/// in src3d/render_command.cpp and src3d/table_3_1.cpp, `compare` in
/// src3d/table_4_1.cpp, the adapted grid's picture in src2d/adapted_grid_picture.cpp.
/// Together with
/// named_shapes<D>() and the instantiations of run_refine<D> in
/// src2d/front_end_2d.cpp and src3d/front_end_3d.cpp, this is all the
/// command line knows of the front ends: nothing includes upward.

#include <ostream>
#include <string>

#include "../io/read_mesh.hpp"
#include "refine_command.hpp"

namespace pillow::app {

/// `pillowref demo2d`: the 2D algorithm (thesis §2.2) step by step, one SVG
/// per step and an index.html to step through them (src2d/).
/// @return process exit status (0).
int run_demo2d(const RefineRequest& q, const std::string& dir, std::ostream& out);

/// `pillowref render MESH -o OUT.svg [--cut x<6] [--color quality|zone|level]
/// [--png OUT.png]`: a 3D cut-away of a hex mesh (src3d/).
struct RenderRequest {
  std::string mesh, output, cut, colour = "quality", png;
  std::string max_memory;  ///< --max-memory; empty: the memory available
  bool allow_special_files = false;
};
int run_render(const RenderRequest& q, std::ostream& out);

/// A 2D adapted overlay grid (`adapt`'s output, read back) as SVG, each
/// element coloured by its `level` cell array (src2d/adapted_grid_picture.cpp).
/// @param caption  lines under the title.
std::string adapted_grid_svg(const io::ReadMesh& m, const std::string& title, const std::vector<std::string>& caption);

/// `pillowref table`: thesis Table 3-1 recomputed beside the thesis's and
/// SPEC §2's numbers (src3d/). @return 0, or 3 when a row is not conformal.
int run_table(std::ostream& out);

/// `pillowref compare [--smooth none|laplace|optimize]`: thesis Table 4-1
/// recomputed, two-refinement against three-refinement (src3d/table_4_1.cpp).
/// @return 0, or 3 when a claim fails on a refinement.
int run_compare(const SmoothOptions& smoothing, std::ostream& out);

}  // namespace pillow::app
