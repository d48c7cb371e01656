/// @file report.cpp
/// Numbers in messages (report.hpp).

#include "report.hpp"

namespace pillow::check {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace pillow::check
