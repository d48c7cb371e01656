// io/parse_number.hpp: the whole token or nothing, correctly rounded,
// overflow to infinity as strtod gives it, a leading '+' allowed.
#include <doctest/doctest.h>

#include <cmath>

#include "common/io/parse_number.hpp"

using namespace pillow;

TEST_CASE("parse_number: integers and reals, whole tokens only") {
  CHECK(io::parse_int64("42") == 42);
  CHECK(io::parse_int64("-7") == -7);
  CHECK(io::parse_int64("+3") == 3);
  CHECK_FALSE(io::parse_int64("1.0"));
  CHECK_FALSE(io::parse_int64(" 1"));
  CHECK_FALSE(io::parse_int64(""));
  CHECK_FALSE(io::parse_int64("9223372036854775808"));
  CHECK(io::parse_double("0.1") == 0.1);
  CHECK(io::parse_double("+2.5e-3") == 2.5e-3);
  CHECK(std::isinf(*io::parse_double("1e400")));
  CHECK(*io::parse_double("-1e400") < 0);
  CHECK(*io::parse_double("1e-400") == 0.0);
  CHECK(std::isnan(*io::parse_double("nan")));
  CHECK(std::isinf(*io::parse_double("inf")));
  CHECK_FALSE(io::parse_double("1.5x"));
  CHECK_FALSE(io::parse_double("0x10"));  // hexadecimal is not a number here
  CHECK_FALSE(io::parse_double("+-1"));
  std::size_t used = 0;
  CHECK(io::parse_double_prefix("4G", used) == 4.0);
  CHECK(used == 1);
}
