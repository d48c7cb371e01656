#pragma once
/// @file report.hpp
/// The result of one check (claims register: proofs/README.md): whether it
/// holds, how many violations were found, and the first one in words naming
/// the element, face or cell.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "../kernel/structured_grid.hpp"

namespace pillow::check {

/// The claims of the register (proofs/README.md, SPEC §4), and the two
/// checks the command line adds: C5 again after smoothing, and the input
/// grid's orientation.
enum class Claim {
  AllCubes,                         ///< C1
  Conformal,                        ///< C2
  PairingRule,                      ///< C3
  ElementCounts,                    ///< C4
  PositiveJacobians,                ///< C5
  GeometryPreserved,                ///< C6
  Deterministic,                    ///< C7
  SmoothingKeptDomainAndQuality,    ///< S1
  PositiveJacobiansAfterSmoothing,  ///< C5 on the smoothed mesh
  InputGridOriented,                ///< the user's node coordinates
  ExternalCheck,                    ///< `pillowref check` on the mesh as written
  NestedElementCounts,              ///< C4 across nested levels (check/nested_counts.hpp)
};

/// The claim's name in reports and JSON, e.g. "C2-conformal" (the one table of names).
std::string_view claim_name(Claim c);

/// One claim's verdict on one mesh. `first` names the first violation found;
/// `violations` counts those found (a check may stop at its first).
struct Report {
  Claim claim = Claim::AllCubes;
  bool ok = true;
  long violations = 0;
  std::string first;  ///< first violation, empty when ok
  int level = 0;      ///< the nested level it was checked on (kernel/nested_levels.hpp); 0: not nested

  void fail(const std::string& what) {
    if (ok) first = what;
    ok = false;
    ++violations;
  }
};

/// A number for a message: 10 significant digits, exponent when needed.
std::string number(double v);

/// "cell (i,j,k)", 0-based indices, as every report names an original cell.
template <int D>
std::string cell_name(const Index<D>& c) {
  std::string s = "cell (";
  for (int d = 0; d < D; ++d) {
    if (d) s += ',';
    s += std::to_string(c[d]);
  }
  return s + ")";
}

/// cell_name() of the cell with lexicographic index `cell` of `grid`.
template <int D>
std::string cell_name(const StructuredGrid<D>& grid, std::int64_t cell) {
  return cell_name<D>(grid.cell_index(cell));
}

}  // namespace pillow::check
