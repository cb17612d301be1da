#include "varm/io/write/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "varm/error.hpp"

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

std::string json_for_script(const std::string& json_text) {
  std::string out;
  out.reserve(json_text.size());
  for (const char c : json_text) {
    switch (c) {
      case '<': out += "\\u003c"; break;
      case '>': out += "\\u003e"; break;
      case '&': out += "\\u0026"; break;
      default: out += c;
    }
  }
  return out;
}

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

SvgCanvas::SvgCanvas(const Eigen::AlignedBox2d& world, double width_px, double margin_px,
                     double top_px, double right_px)
    : world_(world), margin_(margin_px), width_(width_px), top_(top_px), right_(right_px) {
  Eigen::Vector2d size = world_.sizes();
  if (!(size.x() > 1e-9)) size.x() = 1.0;
  if (!(size.y() > 1e-9)) size.y() = 1.0;
  scale_ = (width_px - 2 * margin_px - right_px) / size.x();
  height_ = size.y() * scale_ + 2 * margin_px + top_px;
}

Eigen::AlignedBox2d SvgCanvas::plot_area_px() const {
  return Eigen::AlignedBox2d(Eigen::Vector2d(margin_, margin_ + top_),
                             Eigen::Vector2d(width_ - margin_ - right_, height_ - margin_));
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

double SvgCanvas::scale_bar_length() const {
  return round_scale_length((width_ - 2 * margin_ - right_) / scale_);
}

double round_scale_length(double world_width_m) {
  const double target = world_width_m / 5;
  const double p10 = std::pow(10.0, std::floor(std::log10(target)));
  double len = p10;
  for (double f : {1.0, 2.0, 5.0})
    if (f * p10 <= target) len = f * p10;
  return len;
}

void SvgCanvas::scale_bar() {
  const double len = scale_bar_length();
  const double x0 = margin_, y0 = height_ - margin_ / 2, x1 = x0 + len * scale_;
  body_ << "<path class=\"scale-bar\" d=\"M" << num(x0) << "," << num(y0 - 4) << " V" << num(y0) << " H" << num(x1)
        << " V" << num(y0 - 4) << "\" fill=\"none\" stroke=\"#222\" stroke-width=\"1.5\"/>\n";
  text_px((x0 + x1) / 2, y0 - 7, format_length(len), 11, "middle");
}

double text_width_px(const std::string& s, double size_px) {
  size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;  // UTF-8 code points
  return 0.6 * size_px * static_cast<double>(chars);
}

std::vector<std::string> wrap_text(const std::string& s, double size_px, double max_px) {
  const size_t per_line = std::max<size_t>(1, static_cast<size_t>(max_px / (0.6 * size_px)));
  std::vector<std::string> lines;
  std::string line;
  size_t start = 0;
  while (start <= s.size()) {
    size_t end = s.find(' ', start);
    if (end == std::string::npos) end = s.size();
    std::string word = s.substr(start, end - start);
    start = end + 1;
    while (text_width_px(word, size_px) > max_px) {  // a word longer than a line: cut it
      if (!line.empty()) lines.push_back(line), line.clear();
      lines.push_back(word.substr(0, per_line));
      word = word.substr(per_line);
    }
    const std::string joined = line.empty() ? word : line + " " + word;
    if (text_width_px(joined, size_px) <= max_px) {
      line = joined;
    } else {
      lines.push_back(line);
      line = word;
    }
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

namespace {

constexpr double kSwatchPx = 22, kSwatchGapPx = 5, kKeyGapPx = 16, kRowGapPx = 6;

double key_width(const LegendKey& k, double key_px) {
  return kSwatchPx + kSwatchGapPx + text_width_px(k.label, key_px);
}

// One key with its swatch's left end at x and the text baseline at y.
void draw_key(SvgCanvas& svg, const LegendKey& k, double x, double y, double key_px) {
  const double mid = y - 0.35 * key_px;
  char buf[256];
  switch (k.mark) {
    case LegendKey::Mark::Line:
      std::snprintf(buf, sizeof buf,
                    "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"%.1f\"%s/>",
                    x, mid, x + kSwatchPx, mid, k.colour.c_str(), k.width_px,
                    k.dash.empty() ? "" : (" stroke-dasharray=\"" + k.dash + "\"").c_str());
      break;
    case LegendKey::Mark::Dot:
      std::snprintf(buf, sizeof buf, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"%s\"/>",
                    x + kSwatchPx / 2, mid, 0.4 * key_px, k.colour.c_str());
      break;
    case LegendKey::Mark::Cross: {
      const double h = 0.4 * key_px, c = x + kSwatchPx / 2;
      std::snprintf(buf, sizeof buf,
                    "<path d=\"M%.1f,%.1f L%.1f,%.1f M%.1f,%.1f L%.1f,%.1f\" stroke=\"%s\" stroke-width=\"2.5\"/>",
                    c - h, mid - h, c + h, mid + h, c - h, mid + h, c + h, mid - h, k.colour.c_str());
      break;
    }
    case LegendKey::Mark::Patch:
      std::snprintf(buf, sizeof buf,
                    "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\" stroke=\"#3c4043\"/>",
                    x + 3, mid - 0.4 * key_px, kSwatchPx - 6, 0.8 * key_px, k.colour.c_str());
      break;
  }
  svg.raw(buf);
  svg.text_px(x + kSwatchPx + kSwatchGapPx, y, k.label, key_px);
}

// The rows of keys that fit `max_px`, as index ranges.
std::vector<std::pair<size_t, size_t>> key_rows(const std::vector<LegendKey>& keys, double key_px, double max_px) {
  std::vector<std::pair<size_t, size_t>> rows;
  double x = 0;
  size_t first = 0;
  for (size_t i = 0; i < keys.size(); ++i) {
    const double w = key_width(keys[i], key_px);
    if (i > first && x + w > max_px) {
      rows.emplace_back(first, i);
      first = i;
      x = 0;
    }
    x += w + kKeyGapPx;
  }
  if (first < keys.size()) rows.emplace_back(first, keys.size());
  return rows;
}

std::string box_rect(double x, double y, double w, double h) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "<rect class=\"legend-box\" x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"white\" "
                "fill-opacity=\"0.9\" stroke=\"#dadce0\"/>",
                x, y, w, h);
  return buf;
}

}  // namespace

double FigureHeader::height(double width_px, double margin_px) const {
  const double avail = width_px - 2 * margin_px;
  const double title_h = static_cast<double>(wrap_text(title, title_px, avail).size()) * 1.3 * title_px;
  const double legend_h = keys.empty() ? 0.0
      : static_cast<double>(key_rows(keys, key_px, avail - 12).size()) * (key_px + kRowGapPx) + 8;
  return 10 + title_h + 6 + legend_h + 6;
}

void FigureHeader::draw(SvgCanvas& svg) const {
  const double m = svg.margin(), avail = svg.width() - 2 * m;
  double y = 10;
  svg.raw("<g id=\"title\">");
  for (const std::string& line : wrap_text(title, title_px, avail)) {
    y += 1.3 * title_px;
    svg.text_px(m, y - 0.3 * title_px, line, title_px);
  }
  svg.raw("</g>");
  y += 6;
  if (keys.empty()) return;
  const auto rows = key_rows(keys, key_px, avail - 12);
  double widest = 0;
  for (const auto& [a, b] : rows) {
    double w = 0;
    for (size_t i = a; i < b; ++i) w += key_width(keys[i], key_px) + (i > a ? kKeyGapPx : 0);
    widest = std::max(widest, w);
  }
  const double h = static_cast<double>(rows.size()) * (key_px + kRowGapPx) + 8;
  svg.raw("<g id=\"legend\">");
  svg.raw(box_rect(m, y, widest + 12, h));
  double row_y = y + 4 + key_px;
  for (const auto& [a, b] : rows) {
    double x = m + 6;
    for (size_t i = a; i < b; ++i) {
      draw_key(svg, keys[i], x, row_y, key_px);
      x += key_width(keys[i], key_px) + kKeyGapPx;
    }
    row_y += key_px + kRowGapPx;
  }
  svg.raw("</g>");
}

double width_of_column(const std::vector<LegendKey>& keys, double key_px) {
  double w = 0;
  for (const LegendKey& k : keys) w = std::max(w, key_width(k, key_px));
  return w + 12;
}

Eigen::Vector2d draw_legend_column(SvgCanvas& svg, const std::vector<LegendKey>& keys, double x, double y,
                                   double key_px) {
  const double w = width_of_column(keys, key_px);
  const double h = static_cast<double>(keys.size()) * (key_px + kRowGapPx) + 8;
  svg.raw("<g id=\"legend\">");
  svg.raw(box_rect(x, y, w, h));
  double row_y = y + 4 + key_px;
  for (const LegendKey& k : keys) {
    draw_key(svg, k, x + 6, row_y, key_px);
    row_y += key_px + kRowGapPx;
  }
  svg.raw("</g>");
  return {w, h};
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
