#pragma once
/// @file report.hpp
/// The result of one check (claims register: proofs/README.md): whether it
/// holds, how many violations were found, and the first one in words naming
/// the element, face or cell.

#include <string>

namespace pillow::check {

struct Report {
  std::string claim;      ///< claim id, e.g. "C2-conformal"
  bool ok = true;
  long violations = 0;
  std::string first;      ///< first violation, empty when ok

  void fail(const std::string& what) {
    if (ok) first = what;
    ok = false;
    ++violations;
  }
};

}  // namespace pillow::check
