/// @file suite_command.cpp
/// `pillowref suite` (suite_command.hpp): the kit's folder, its index and README.

#include "suite_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>

#include "conformance_case_files.hpp"

namespace pillow::app {

namespace {

namespace fs = std::filesystem;

/// The kit's own README: how to run it (README "Conformance kit" has the format in full).
std::string kit_readme(const SuiteRequest& q, const std::vector<CaseRecord>& cases) {
  std::string s =
      "# pillowref conformance kit\n\n"
      "Written by `pillowref suite` (pillowref " + q.version + ", kit format " + std::to_string(kKitFormatVersion) +
      ", level " + q.level + "). Each folder is one case of two-refinement by pillowing (J. B. Malone, *Two-Refinement "
      "by Pillowing for Structured Hexahedral Meshes*, BYU), or, where `input.json` says `\"refinement\": 3`, of "
      "three-refinement by the same algorithm with one-layer slice pairs (3^D elements per selected cell):\n\n"
      "- `input.json`: the grid (cells per axis), `nodes` (a node file, `x y [z]` a line, axis 1 fastest, or null for "
      "unit spacing), `cells` (the selected cells, `i j [k]` a line, 0-based), the Alternative, the pass axes in "
      "order (1-based), the pair offset (0: slice pairs {0,1}, {2,3}, ...; 1: {0}, {1,2}, ...), how shrink sets are "
      "gathered, whether the saddle repair is on; and the commands that reproduce, check and compare the case;\n"
      "- `reference.vtu`: the reference output, refined without smoothing (node positions are the reference's "
      "placement; only the topology is compared);\n"
      "- `answers.json`: element and node counts, the transition zone (cells, increase, histogram of elements per "
      "cell), elements added per pass, repairs, and the claims that hold;\n"
      "- `elements_per_cell.txt`: every original cell with the number of elements whose centroid it holds and the "
      "signature of its local pattern.\n\n"
      "To test an implementation: refine each case's input with it, write the result as .vtu, .vtk or .msh, and "
      "run, in the case's folder,\n\n"
      "    pillowref diff THEIRS.vtu --case .\n\n"
      "It runs `pillowref check` on your mesh, then compares it with `reference.vtu` original cell by original cell "
      "(by element centroids, never by numbering) and prints `identical topology`, `same counts, different patterns "
      "in N cells` or `N cells differ`, with the first cells that differ; exit status 0 only for identical topology "
      "and a mesh that passes every check, 3 otherwise, 1 on bad input. `--json` writes the report for machines.\n\n"
      "| case | D | selected cells | elements | what it exercises |\n|---|---:|---:|---:|---|\n";
  for (const CaseRecord& c : cases)
    s += "| `" + c.name + "` | " + std::to_string(c.dimension) + " | " + std::to_string(c.selected_cells) + " | " +
         std::to_string(c.elements) + " | " + c.description + " |\n";
  return s;
}

/// Whether `dir` holds an earlier kit and nothing else: a kit.json of this
/// program's format, its README.md, and case folders (each with an input.json).
bool earlier_kit(const fs::path& dir) {
  std::error_code ec;
  std::ifstream in(dir / "kit.json");
  std::string head(256, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (head.find("\"format\": \"pillowref-conformance-kit ") == std::string::npos) return false;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == "kit.json" || name == "README.md") continue;
    if (!e.is_directory(ec) || e.is_symlink(ec) || !fs::is_regular_file(e.path() / "input.json", ec)) return false;
  }
  return !ec;
}

/// Whether `dir` may receive the kit: absent, an empty folder, or an earlier kit.
bool replaceable(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir, ec))) return true;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return false;
  return fs::is_empty(dir, ec) || earlier_kit(dir);
}

}  // namespace

int run_suite(const SuiteRequest& q, std::ostream& out) {
  if (q.level != "smoke" && q.level != "full")
    throw std::invalid_argument("--level " + q.level + ": expected smoke or full");
  if (q.dimension != 0 && q.dimension != 2 && q.dimension != 3)
    throw std::invalid_argument("--dimension: expected 2, 3 or both");
  if (q.dir.empty()) throw std::invalid_argument("suite: give the kit's folder with -o DIR");
  // The folder by its absolute name without a trailing separator ("kit/", "." and "a/.." name a folder too).
  fs::path dir = fs::absolute(fs::path(q.dir)).lexically_normal();
  while (!dir.has_filename() && dir != dir.root_path()) dir = dir.parent_path();
  if (dir == dir.root_path()) throw std::invalid_argument(q.dir + ": the root folder cannot be a kit");
  {
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec).lexically_normal();
    const auto [end, rest] = std::mismatch(dir.begin(), dir.end(), cwd.begin(), cwd.end());
    if (!ec && end == dir.end())
      throw std::invalid_argument(q.dir + ": is the current folder or holds it; write the kit from outside it");
  }
  if (!replaceable(dir))
    throw std::invalid_argument(q.dir + ": exists and is neither an empty folder nor a conformance kit (kit.json); "
                                "refusing to replace it");
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) throw std::invalid_argument(q.dir + ": its folder " + parent.string() + " does not exist");
  const fs::path staging = parent / ("." + dir.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(staging, ec);
  if (!fs::create_directory(staging, ec))
    throw std::runtime_error(staging.string() + ": cannot create the kit's temporary folder (" + ec.message() + ")");
  try {
    std::vector<CaseRecord> written;
    for (const ConformanceCase& c : conformance_cases()) {
      if (q.dimension && c.dimension != q.dimension) continue;
      if (q.level == "smoke" && !c.smoke) continue;
      const fs::path case_dir = staging / c.name;
      fs::create_directory(case_dir);
      written.push_back(c.dimension == 2 ? write_case<2>(c, case_dir) : write_case<3>(c, case_dir));
      const CaseRecord& w = written.back();
      out << std::left << std::setw(40) << w.name << std::right << std::setw(3) << w.dimension << "D"
          << std::setw(7) << w.selected_cells << " selected" << std::setw(9) << w.elements << " elements\n";
    }
    nlohmann::ordered_json j;
    j["format"] = "pillowref-conformance-kit " + std::to_string(kKitFormatVersion);
    j["pillowref"] = q.version;
    j["level"] = q.level;
    j["dimension"] = q.dimension ? nlohmann::ordered_json(q.dimension) : nlohmann::ordered_json("both");
    nlohmann::ordered_json cases = nlohmann::ordered_json::array();
    for (const CaseRecord& c : written)
      cases.push_back({{"name", c.name},
                       {"dimension", c.dimension},
                       {"description", c.description},
                       {"selected_cells", c.selected_cells},
                       {"elements", c.elements}});
    j["cases"] = cases;
    write_kit_file(staging / "README.md", kit_readme(q, written));
    write_kit_file(staging / "kit.json", j.dump(2) + "\n");
    // Replace an earlier kit by renames only: the old one is moved aside, the
    // new one takes its name, and the old one is put back if that fails.
    const bool existed = fs::exists(fs::symlink_status(dir, ec));
    const fs::path old = parent / ("." + dir.filename().string() + ".old-" + std::to_string(::getpid()));
    if (existed) fs::rename(dir, old);
    try {
      fs::rename(staging, dir);
    } catch (...) {
      if (existed) fs::rename(old, dir, ec);
      throw;
    }
    if (existed) fs::remove_all(old, ec);
    out << written.size() << " cases written to " << q.dir << "\n";
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  return 0;
}

}  // namespace pillow::app
