/// @file conformance_case_files.cpp
/// The files of a conformance-kit case (conformance_case_files.hpp).

#include "conformance_case_files.hpp"

#include <nlohmann/json.hpp>

#include "../io/output_file.hpp"
#include "../io/printable.hpp"
#include "../io/text_file.hpp"
#include "suite_command.hpp"

namespace pillow::app {

namespace {

std::string join(const std::vector<int>& v, const char* sep) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? sep : "") + std::to_string(v[k]);
  return s;
}

/// The command lines of a case, run from inside the case's folder.
std::string region_options(const CaseInput& in) {
  return "--grid " + join(in.grid, "x") + (in.nodes ? " --nodes nodes.txt" : "") + " --select-file cells.txt";
}

}  // namespace

void write_kit_file(const std::filesystem::path& path, const std::string& text) {
  io::OutputFile f(path.string());
  f.stream() << text;
  io::commit_together({&f});
}

void write_case_input(const std::filesystem::path& dir, const CaseInput& in) {
  std::string cells = "# the selected cells (the uniform refinement zone), 0-based, one 'i j";
  cells += in.grid.size() == 3 ? " k' a line\n" : "' a line\n";
  for (const auto& c : in.cells) cells += join(c, " ") + "\n";
  write_kit_file(dir / "cells.txt", cells);
  nlohmann::ordered_json j;
  j["format"] = "pillowref-conformance-case " + std::to_string(kKitFormatVersion);
  j["name"] = in.name;
  j["description"] = in.description;
  j["dimension"] = in.grid.size();
  j["grid"] = in.grid;
  j["nodes"] = in.nodes ? nlohmann::ordered_json("nodes.txt") : nlohmann::ordered_json(nullptr);
  j["cells"] = "cells.txt";
  j["selected_cells"] = in.cells.size();
  j["refinement"] = in.refinement;
  j["alternative"] = std::string(1, in.alternative);
  j["axes"] = in.axes;
  j["pair_offset"] = in.pair_offset;
  j["shrink_set_selection"] = in.whole_cell ? "whole-cell" : "element";
  j["saddle_repair"] = in.saddle_repair;
  j["smoothing"] = "none";
  j["reference"] = "reference.vtu";
  const std::string options = " --alternative " + std::string(1, in.alternative) + " --axes " + join(in.axes, ",") +
                              " --pair-offset " + std::to_string(in.pair_offset) +
                              (in.whole_cell ? " --whole-cell" : "") + (in.saddle_repair ? "" : " --saddle-repair off") +
                              (in.refinement == 3 ? " --refinement 3" : "");
  j["commands"] = {
      {"refine", "pillowref refine " + region_options(in) + options + " --smooth none -o reference.vtu"},
      {"check", "pillowref check THEIRS.vtu " + region_options(in) + (in.refinement == 3 ? " --expect 3" : "")},
      {"diff", "pillowref diff THEIRS.vtu --case ."}};
  write_kit_file(dir / "input.json", j.dump(2) + "\n");
}

void write_case_answers(const std::filesystem::path& dir, const CaseAnswers& a) {
  const Summary& s = a.summary;
  // The summary's own keys (summary.hpp, INTERPRETATIONS I8), those that say what the refinement made.
  const nlohmann::ordered_json summary = to_json(s);
  nlohmann::ordered_json j;
  j["format"] = "pillowref-conformance-answers " + std::to_string(kKitFormatVersion);
  j["elements"] = s.elements;
  j["nodes"] = a.nodes;
  for (const char* key : {"original_cells", "urz_cells", "urz_elements", "tz_cells", "tz_increase", "tz_histogram",
                          "new_elements_per_pass", "manifold_repairs", "saddle_repairs", "residual_saddles"})
    j[key] = summary.at(key);
  nlohmann::ordered_json claims = nlohmann::ordered_json::array();
  for (const check::Report& r : s.claims) claims.push_back(std::string(check::claim_name(r.claim)));
  j["claims_that_hold"] = claims;
  j["check"] = std::string("pillowref check passes (every check, ") + (s.refinement == 3 ? "3^D" : "2^D") +
               " elements in every selected cell)";
  j["elements_per_cell"] = "elements_per_cell.txt";
  write_kit_file(dir / "answers.json", j.dump(2) + "\n");
  const bool three = !a.cells.empty() && a.cells.front().index.size() == 3;
  std::string t = std::string("# every original cell, lexicographic (axis 1 fastest): i j") + (three ? " k" : "") +
                  ", selected (1) or not (0), the elements whose centroid it holds, the elements whose original_cell it is, the "
                  "signature of its pattern (by centroid)\n";
  for (const CellAnswer& c : a.cells)
    t += join(c.index, " ") + " " + (c.selected ? "1 " : "0 ") + std::to_string(c.elements) + " " +
         std::to_string(c.parent_elements) + " " + c.pattern + "\n";
  write_kit_file(dir / "elements_per_cell.txt", t);
}

RefineRequest read_case_request(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "input.json";
  const std::string name = file.string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(io::read_text_file(name, "case input"));
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(name + ": not a conformance case's input.json (" + e.what() + ")");
  }
  auto need = [&](const char* key) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key)) throw std::invalid_argument(name + ": no \"" + std::string(key) + "\"");
    return j[key];
  };
  RefineRequest q;
  try {
    const std::string format = need("format").get<std::string>();
    if (format != "pillowref-conformance-case " + std::to_string(kKitFormatVersion))
      throw std::invalid_argument(name + ": format \"" + io::printable(format, 60) + "\", this pillowref reads \"" +
                                  "pillowref-conformance-case " + std::to_string(kKitFormatVersion) + "\"");
    // Integers in range, checked here so that the message names the file (a
    // JSON number is a double, and a cast of 1e20 to int is undefined).
    auto integer = [&](const nlohmann::json& v, const char* key, long lo, long hi) {
      if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
        throw std::invalid_argument(name + ": \"" + key + "\" holds " + io::printable(v.dump(), 40) +
                                    ", not an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
      return static_cast<int>(v.get<long long>());
    };
    const nlohmann::json& grid = need("grid");
    if (!grid.is_array() || (grid.size() != 2 && grid.size() != 3))
      throw std::invalid_argument(name + ": \"grid\" needs 2 or 3 extents");
    for (const auto& v : grid) q.grid.push_back(integer(v, "grid", 1, 1 << 20));
    if (!need("nodes").is_null()) q.nodes_file = (dir / need("nodes").get<std::string>()).string();
    q.select_files.push_back((dir / need("cells").get<std::string>()).string());
    const auto a = parse_alternative(need("alternative").get<std::string>());
    if (!a) throw std::invalid_argument(name + ": \"alternative\" is not A, B, C or D");
    q.alternative = *a;
    const nlohmann::json& axes = need("axes");
    if (!axes.is_array() || axes.empty() || axes.size() > q.grid.size())
      throw std::invalid_argument(name + ": \"axes\" needs 1 to " + std::to_string(q.grid.size()) + " pass axes");
    for (const auto& v : axes) {
      const int a = integer(v, "axes", 1, static_cast<long>(q.grid.size()));
      if (std::find(q.axes.begin(), q.axes.end(), a) != q.axes.end())
        throw std::invalid_argument(name + ": \"axes\" names axis " + std::to_string(a) + " twice");
      q.axes.push_back(a);
    }
    q.pair_offset = integer(need("pair_offset"), "pair_offset", 0, 1);
    const std::string selection = need("shrink_set_selection").get<std::string>();
    if (selection != "element" && selection != "whole-cell")
      throw std::invalid_argument(name + ": \"shrink_set_selection\" is " + io::printable(selection, 40) +
                                  ", not element or whole-cell");
    q.whole_cell = selection == "whole-cell";
    q.saddle_repair = need("saddle_repair").get<bool>();
    q.refinement = integer(need("refinement"), "refinement", 2, 3);
    q.smooth = SmoothMethod::None;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(name + ": a value of the wrong type (" + std::string(e.what()) + ")");
  }
  return q;
}

}  // namespace pillow::app
