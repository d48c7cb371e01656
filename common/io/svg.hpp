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

inline std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

class Svg {
 public:
  Svg(double width, double height) : width_(width), height_(height) { body_ << std::fixed << std::setprecision(2); }

  /// A filled polygon through (x_i, y_i) in pixels; `data` becomes data-* attributes.
  void polygon(const std::vector<std::pair<double, double>>& points, const std::string& fill, const std::string& stroke, double stroke_width,
               const std::string& extra = "") {
    body_ << "<polygon points=\"";
    for (std::size_t i = 0; i < points.size(); ++i) body_ << (i ? " " : "") << points[i].first << "," << points[i].second;
    body_ << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\" stroke-width=\"" << stroke_width << "\"" << extra << "/>\n";
  }
  void rect(double x, double y, double w, double h, const std::string& fill, const std::string& stroke) {
    body_ << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\"/>\n";
  }
  void text(double x, double y, const std::string& s, double size = 14, const std::string& weight = "normal") {
    body_ << "<text x=\"" << x << "\" y=\"" << y << "\" font-family=\"sans-serif\" font-size=\"" << size << "\" font-weight=\"" << weight << "\">"
          << xml_escape(s) << "</text>\n";
  }
  /// The document; `attributes` are added to the root element.
  std::string str(const std::string& title, const std::string& attributes = "") const {
    std::ostringstream o;
    o << std::fixed << std::setprecision(0);
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << width_ << "\" height=\""
      << height_ << "\" viewBox=\"0 0 " << width_ << " " << height_ << "\"" << attributes << ">\n<title>" << xml_escape(title) << "</title>\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << width_ << "\" height=\"" << height_ << "\" fill=\"white\"/>\n"
      << body_.str() << "</svg>\n";
    return o.str();
  }

 private:
  double width_, height_;
  std::ostringstream body_;
};

}  // namespace pillow::io
