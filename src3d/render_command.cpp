/// @file render_command.cpp
/// `pillowref render MESH -o OUT.svg [--cut x<6] [--color quality|zone|level]
/// [--png OUT.png]`: a 3D cut-away (cutaway.hpp) of a hex mesh read from a
/// .vtu or .vtk file; the PNG through rsvg-convert when it is installed.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "../common/app/front_ends.hpp"
#include "../common/app/input_mesh.hpp"
#include "../common/io/output_file.hpp"
#include "cutaway.hpp"

namespace pillow::app {

namespace {
std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

}  // namespace

int run_render(const RenderRequest& q, std::ostream& out) {
  CutawayOptions opt;
  if (!q.cut.empty()) opt.cut = parse_cut(q.cut);
  if (q.colour != "quality" && q.colour != "zone" && q.colour != "level")
    throw std::invalid_argument("--color " + q.colour + ": expected quality, zone or level");
  opt.colour = q.colour == "zone"    ? CutawayColour::Zone
               : q.colour == "level" ? CutawayColour::Level
                                     : CutawayColour::Quality;
  const io::ReadMesh m = read_input_mesh(q.mesh, q.max_memory, q.allow_special_files);
  io::require_only_cubes(m, q.mesh);
  io::require_finite_points(m, q.mesh);
  const std::string title = std::filesystem::path(q.mesh).filename().string() +
                            (q.cut.empty() ? "" : ", cut " + q.cut) + ", coloured by " +
                            (opt.colour == CutawayColour::Zone    ? "zone"
                             : opt.colour == CutawayColour::Level ? "level"
                                                                  : "scaled Jacobian");
  io::OutputFile svg(q.output);
  const CutawayResult r = in_phase("drawing " + q.output, [&] { return cutaway_svg(m, opt, title); });
  if (r.elements_kept == 0) throw std::invalid_argument("--cut " + q.cut + " keeps no element of " + q.mesh);
  svg.stream() << r.svg;
  std::vector<io::OutputFile*> outputs{&svg};
  // The PNG is rsvg-convert's rendering of the same picture, committed with the SVG.
  std::unique_ptr<io::OutputFile> png;
  const bool converter = !q.png.empty() && std::system("command -v rsvg-convert > /dev/null 2>&1") == 0;
  if (converter) {
    png = std::make_unique<io::OutputFile>(q.png, io::OutputFile::Temporary::Named);
    FILE* pipe = ::popen(("rsvg-convert -o " + shell_quote(png->temporary_path())).c_str(),
                         "w");  // the SVG on its standard input
    if (!pipe) throw std::runtime_error(q.png + ": cannot start rsvg-convert");
    const bool sent = std::fwrite(r.svg.data(), 1, r.svg.size(), pipe) == r.svg.size();
    if (::pclose(pipe) != 0 || !sent) throw std::runtime_error(q.png + ": rsvg-convert failed");
    outputs.push_back(png.get());
  }
  io::commit_together(outputs);
  out << "wrote " << q.output << ": " << r.faces_drawn << " faces of " << r.elements_kept << " elements\n";
  if (converter) out << "wrote " << q.png << "\n";
  if (!q.png.empty() && !converter) out << "rsvg-convert is not installed (Debian: librsvg2-bin); wrote only the SVG\n";
  return 0;
}

}  // namespace pillow::app
