// kernel/alternative.hpp: the Alternatives as the rule of each pass (thesis
// §3.1; SPEC §1): A = B,B,B without congruence; B = B,B,B; C = B,C,C; D = B,B,C.
#include <doctest/doctest.h>

#include "common/kernel/alternative.hpp"

using namespace pillow;

TEST_CASE("Alternatives: the rule of each pass in 3D and 2D, and congruence") {
  using R = RefinementRule;
  const R b = R::B, c = R::C;
  CHECK((rule_of_pass(Alternative::A, 0, 3) == b && rule_of_pass(Alternative::A, 1, 3) == b && rule_of_pass(Alternative::A, 2, 3) == b));
  CHECK((rule_of_pass(Alternative::B, 0, 3) == b && rule_of_pass(Alternative::B, 1, 3) == b && rule_of_pass(Alternative::B, 2, 3) == b));
  CHECK((rule_of_pass(Alternative::C, 0, 3) == b && rule_of_pass(Alternative::C, 1, 3) == c && rule_of_pass(Alternative::C, 2, 3) == c));
  CHECK((rule_of_pass(Alternative::D, 0, 3) == b && rule_of_pass(Alternative::D, 1, 3) == b && rule_of_pass(Alternative::D, 2, 3) == c));
  // 2D: pass 2 follows the table, D's C applies only to a third pass.
  CHECK(rule_of_pass(Alternative::D, 1, 2) == b);
  CHECK(rule_of_pass(Alternative::C, 1, 2) == c);
  CHECK_FALSE(uses_congruence(Alternative::A));
  CHECK(uses_congruence(Alternative::D));
  CHECK(parse_alternative("c") == Alternative::C);
  CHECK_FALSE(parse_alternative("E").has_value());
  CHECK_FALSE(parse_alternative("DD").has_value());
  CHECK(to_char(Alternative::B) == 'B');
}
