#pragma once
/// @file alternative.hpp
/// The thesis's Alternatives A–D (§3.1, Table 3-1) as the rule used in each
/// pass, and the refinement-element rules B and C (SPEC §1 "Refinement
/// elements R").

#include <optional>
#include <string_view>

namespace pillow {

enum class Alternative { A, B, C, D };

/// Which elements form R in a pass.
enum class RefinementRule {
  B,  ///< elements descending from Ω_URZ cells (thesis §2.3.2)
  C,  ///< rule B plus elements in, or created by, an earlier pass's shrink set (§2.3.3)
};

/// Rule of pass `pass` (0-based): A = B,B,B; B = B,B,B; C = B,C,C; D = B,B,C.
/// In 2D the second pass follows the same table (B for A/B/D, C for C).
constexpr RefinementRule rule_of_pass(Alternative alt, int pass, int passes) {
  if (pass == 0) return RefinementRule::B;
  switch (alt) {
    case Alternative::A:
    case Alternative::B:
      return RefinementRule::B;
    case Alternative::C:
      return RefinementRule::C;
    case Alternative::D:
      return (pass == 2 && passes == 3) ? RefinementRule::C : RefinementRule::B;
  }
  return RefinementRule::B;
}

/// Alternative A skips the congruence closure (Fig. 3-1); B, C, D keep it.
constexpr bool uses_congruence(Alternative alt) { return alt != Alternative::A; }

/// 'A', 'B', 'C' or 'D'.
char to_char(Alternative a);

/// "A".."D" (either case), or nullopt.
std::optional<Alternative> parse_alternative(std::string_view s);

}  // namespace pillow
