// io/svg.hpp: escaped text, one element per call, the document's size.
#include <doctest/doctest.h>

#include "common/io/svg.hpp"

using namespace pillow;

TEST_CASE("svg: escaped text, polygons and rectangles, the size in the root element") {
  CHECK(io::xml_escape("a<b & \"c\">") == "a&lt;b &amp; &quot;c&quot;&gt;");
  io::Svg svg(200, 100);
  svg.polygon({{0, 0}, {10, 0}, {10, 10}}, "#ff0000", "#000000", 0.5, " data-k=\"1\"");
  svg.rect(1, 2, 3, 4, "#00ff00", "none");
  svg.text(5, 6, "x < y");
  const std::string s = svg.str("a & b", " data-steps=\"3\"");
  CHECK(s.find("width=\"200\" height=\"100\"") != std::string::npos);
  CHECK(s.find("<title>a &amp; b</title>") != std::string::npos);
  CHECK(s.find("points=\"0.00,0.00 10.00,0.00 10.00,10.00\"") != std::string::npos);
  CHECK(s.find("data-k=\"1\"") != std::string::npos);
  CHECK(s.find(">x &lt; y</text>") != std::string::npos);
  CHECK(s.find("data-steps=\"3\"") != std::string::npos);
}
