/// @file svg.cpp
/// SVG documents (svg.hpp).

#include "svg.hpp"

#include <iomanip>

namespace pillow::io {

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

Svg::Svg(double width, double height) : width_(width), height_(height) { body_ << std::fixed << std::setprecision(2); }

void Svg::polygon(const std::vector<std::pair<double, double>>& points, const std::string& fill,
                  const std::string& stroke, double stroke_width, const std::string& extra) {
  body_ << "<polygon points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) body_ << (i ? " " : "") << points[i].first << "," << points[i].second;
  body_ << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\" stroke-width=\"" << stroke_width << "\"" << extra
        << "/>\n";
}

void Svg::rect(double x, double y, double w, double h, const std::string& fill, const std::string& stroke) {
  body_ << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h << "\" fill=\"" << fill
        << "\" stroke=\"" << stroke << "\"/>\n";
}

void Svg::text(double x, double y, const std::string& s, double size, const std::string& weight) {
  body_ << "<text x=\"" << x << "\" y=\"" << y << "\" font-family=\"sans-serif\" font-size=\"" << size
        << "\" font-weight=\"" << weight << "\">" << xml_escape(s) << "</text>\n";
}

std::string Svg::str(const std::string& title, const std::string& attributes) const {
  std::ostringstream o;
  o << std::fixed << std::setprecision(0);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\""
    << width_ << "\" height=\"" << height_ << "\" viewBox=\"0 0 " << width_ << " " << height_ << "\"" << attributes
    << ">\n<title>" << xml_escape(title) << "</title>\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << width_ << "\" height=\"" << height_ << "\" fill=\"white\"/>\n"
    << body_.str() << "</svg>\n";
  return o.str();
}

}  // namespace pillow::io
