#include "varm/io/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace varm::io {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string dash_attr(const std::string& dash) {
  return dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"";
}

}  // namespace

std::string escape_xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgCanvas::SvgCanvas(const Eigen::AlignedBox2d& world, double width_px, double margin_px)
    : world_(world), margin_(margin_px), width_(width_px) {
  Eigen::Vector2d size = world_.sizes();
  if (!(size.x() > 1e-9)) size.x() = 1.0;
  if (!(size.y() > 1e-9)) size.y() = 1.0;
  scale_ = (width_px - 2 * margin_px) / size.x();
  height_ = size.y() * scale_ + 2 * margin_px;
}

Eigen::Vector2d SvgCanvas::to_px(const Eigen::Vector2d& p) const {
  return {margin_ + (p.x() - world_.min().x()) * scale_,
          height_ - margin_ - (p.y() - world_.min().y()) * scale_};
}

void SvgCanvas::polyline(const std::vector<Eigen::Vector2d>& pts, const std::string& stroke,
                         double width_px, double opacity, const std::string& dash) {
  if (pts.size() < 2) return;
  body_ << "<polyline fill=\"none\" stroke=\"" << stroke << "\" stroke-width=\"" << num(width_px)
        << "\" stroke-opacity=\"" << num(opacity) << "\" stroke-linejoin=\"round\""
        << dash_attr(dash) << " points=\"";
  for (const auto& p : pts) {
    const Eigen::Vector2d q = to_px(p);
    body_ << num(q.x()) << "," << num(q.y()) << " ";
  }
  body_ << "\"/>\n";
}

void SvgCanvas::polygon(const std::vector<Eigen::Vector2d>& pts, const std::string& fill,
                        const std::string& stroke, double opacity) {
  body_ << "<polygon fill=\"" << fill << "\" fill-opacity=\"" << num(opacity) << "\" stroke=\""
        << stroke << "\" points=\"";
  for (const auto& p : pts) {
    const Eigen::Vector2d q = to_px(p);
    body_ << num(q.x()) << "," << num(q.y()) << " ";
  }
  body_ << "\"/>\n";
}

void SvgCanvas::line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& stroke,
                     double width_px, double opacity, const std::string& dash) {
  const Eigen::Vector2d p = to_px(a), q = to_px(b);
  body_ << "<line x1=\"" << num(p.x()) << "\" y1=\"" << num(p.y()) << "\" x2=\"" << num(q.x())
        << "\" y2=\"" << num(q.y()) << "\" stroke=\"" << stroke << "\" stroke-width=\""
        << num(width_px) << "\" stroke-opacity=\"" << num(opacity) << "\" stroke-linecap=\"round\""
        << dash_attr(dash) << "/>\n";
}

void SvgCanvas::circle(const Eigen::Vector2d& c, double radius, const std::string& fill,
                       const std::string& stroke, double stroke_px, double opacity,
                       const std::string& dash) {
  const Eigen::Vector2d p = to_px(c);
  body_ << "<circle cx=\"" << num(p.x()) << "\" cy=\"" << num(p.y()) << "\" r=\""
        << num(radius * scale_) << "\" fill=\"" << fill << "\" fill-opacity=\"" << num(opacity)
        << "\" stroke=\"" << stroke << "\" stroke-width=\"" << num(stroke_px) << "\""
        << dash_attr(dash) << "/>\n";
}

void SvgCanvas::dot(const Eigen::Vector2d& c, double radius_px, const std::string& fill,
                    double opacity) {
  const Eigen::Vector2d p = to_px(c);
  body_ << "<circle cx=\"" << num(p.x()) << "\" cy=\"" << num(p.y()) << "\" r=\"" << num(radius_px)
        << "\" fill=\"" << fill << "\" fill-opacity=\"" << num(opacity) << "\"/>\n";
}

void SvgCanvas::cross(const Eigen::Vector2d& c, double size_px, const std::string& stroke) {
  const Eigen::Vector2d p = to_px(c);
  const double h = size_px / 2;
  body_ << "<path d=\"M" << num(p.x() - h) << "," << num(p.y() - h) << " L" << num(p.x() + h) << ","
        << num(p.y() + h) << " M" << num(p.x() - h) << "," << num(p.y() + h) << " L"
        << num(p.x() + h) << "," << num(p.y() - h) << "\" stroke=\"" << stroke
        << "\" stroke-width=\"2.5\"/>\n";
}

void SvgCanvas::text(const Eigen::Vector2d& p, const std::string& s, double size_px,
                     const std::string& anchor, const std::string& fill) {
  const Eigen::Vector2d q = to_px(p);
  text_px(q.x(), q.y(), s, size_px, anchor, fill);
}

void SvgCanvas::text_px(double x, double y, const std::string& s, double size_px,
                        const std::string& anchor, const std::string& fill) {
  body_ << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-size=\"" << num(size_px)
        << "\" font-family=\"sans-serif\" text-anchor=\"" << anchor << "\" fill=\"" << fill
        << "\">" << escape_xml(s) << "</text>\n";
}

void SvgCanvas::scale_bar() {
  // A 1-2-5 length near a fifth of the width.
  const double target = (width_ - 2 * margin_) / scale_ / 5;
  const double p10 = std::pow(10.0, std::floor(std::log10(target)));
  double len = p10;
  for (double f : {1.0, 2.0, 5.0})
    if (f * p10 <= target) len = f * p10;
  const double x0 = margin_, y0 = height_ - margin_ / 2, x1 = x0 + len * scale_;
  body_ << "<path d=\"M" << num(x0) << "," << num(y0 - 4) << " V" << num(y0) << " H" << num(x1)
        << " V" << num(y0 - 4) << "\" fill=\"none\" stroke=\"#222\" stroke-width=\"1.5\"/>\n";
  char label[32];
  if (len >= 1)
    std::snprintf(label, sizeof label, "%g m", len);
  else
    std::snprintf(label, sizeof label, "%g cm", len * 100);
  text_px((x0 + x1) / 2, y0 - 7, label, 11, "middle");
}

std::string SvgCanvas::str() const {
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width_) << "\" height=\""
      << num(height_) << "\" viewBox=\"0 0 " << num(width_) << " " << num(height_) << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << body_.str() << "</svg>\n";
  return out.str();
}

}  // namespace varm::io
