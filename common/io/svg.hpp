#pragma once
/// @file svg.hpp
/// A small SVG 1.1 document builder (W3C SVG 1.1: svg, polygon, rect, text,
/// title): just what the step pictures and the cut-aways draw. Text is
/// escaped; numbers are written with 2 decimals (pixels).

#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace pillow::io {

/// `s` with the characters XML reserves written as entities.
std::string xml_escape(const std::string& s);

/// An SVG document built element by element (pixels, origin top left).
class Svg {
 public:
  Svg(double width, double height);

  /// A filled polygon through (x_i, y_i) in pixels; `extra` is added to the element (data-* attributes).
  void polygon(const std::vector<std::pair<double, double>>& points, const std::string& fill, const std::string& stroke,
               double stroke_width, const std::string& extra = "");
  void rect(double x, double y, double w, double h, const std::string& fill, const std::string& stroke);
  void text(double x, double y, const std::string& s, double size = 14, const std::string& weight = "normal");
  /// The document; `attributes` are added to the root element.
  std::string str(const std::string& title, const std::string& attributes = "") const;

 private:
  double width_, height_;
  std::ostringstream body_;
};

}  // namespace pillow::io
