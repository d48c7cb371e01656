#pragma once
/// @file render_command.hpp
/// `pillowref render MESH -o OUT.svg [--cut x<6] [--color quality|zone]
/// [--png OUT.png]`: a 3D cut-away (cutaway.hpp) of a hex mesh read from a
/// .vtu or .vtk file; the PNG through rsvg-convert when it is installed.

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "../common/io/atomic_file.hpp"
#include "cutaway.hpp"

namespace pillow::app {

struct RenderRequest {
  std::string mesh, output, cut, colour = "quality", png;
};

inline std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

inline int run_render(const RenderRequest& q, std::ostream& out) {
  CutawayOptions opt;
  if (!q.cut.empty()) opt.cut = parse_cut(q.cut);
  if (q.colour != "quality" && q.colour != "zone") throw std::invalid_argument("--color " + q.colour + ": expected quality or zone");
  opt.colour = q.colour == "zone" ? CutawayColour::Zone : CutawayColour::Quality;
  const io::ReadMesh m = io::read_mesh(q.mesh);
  io::require_only_cubes(m, q.mesh);
  const std::string title = std::filesystem::path(q.mesh).filename().string() + (q.cut.empty() ? "" : ", cut " + q.cut) + ", coloured by " +
                            (opt.colour == CutawayColour::Zone ? "zone" : "scaled Jacobian");
  const CutawayResult r = cutaway_svg(m, opt, title);
  if (r.elements_kept == 0) throw std::invalid_argument("--cut " + q.cut + " keeps no element of " + q.mesh);
  io::write_file_atomically(q.output, r.svg);
  out << "wrote " << q.output << ": " << r.faces_drawn << " faces of " << r.elements_kept << " elements\n";
  if (!q.png.empty()) {
    if (std::system("command -v rsvg-convert > /dev/null 2>&1") != 0) {
      out << "rsvg-convert is not installed (Debian: librsvg2-bin); wrote only the SVG\n";
      return 0;
    }
    const std::string tmp = q.png + ".tmp";
    if (std::system(("rsvg-convert " + shell_quote(q.output) + " -o " + shell_quote(tmp)).c_str()) != 0) {
      std::filesystem::remove(tmp);
      throw std::runtime_error(q.png + ": rsvg-convert failed");
    }
    std::filesystem::rename(tmp, q.png);
    out << "wrote " << q.png << "\n";
  }
  return 0;
}

}  // namespace pillow::app
