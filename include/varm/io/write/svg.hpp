#pragma once
// A small SVG canvas in world coordinates (metres, y up), for pictures of arms,
// traces and obstacles.

#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace varm::io {

class SvgCanvas {
 public:
  /// `world` is the region to show (grown by `margin_px` on every side);
  /// the picture is `width_px` wide and as tall as the region's aspect needs.
  /// `top_px` and `right_px` add bands above and right of the plot (title,
  /// legend) that the world never reaches.
  SvgCanvas(const Eigen::AlignedBox2d& world, double width_px = 800, double margin_px = 40,
            double top_px = 0, double right_px = 0);

  Eigen::Vector2d to_px(const Eigen::Vector2d& p) const;
  /// The world region in pixels: [x0, y0] top left, [x1, y1] bottom right.
  Eigen::AlignedBox2d plot_area_px() const;
  double margin() const { return margin_; }
  double top() const { return top_; }
  double scale() const { return scale_; }  ///< pixels per metre
  double width() const { return width_; }
  double height() const { return height_; }

  void polyline(const std::vector<Eigen::Vector2d>& pts, const std::string& stroke,
                double width_px, double opacity = 1.0, const std::string& dash = "");
  void polygon(const std::vector<Eigen::Vector2d>& pts, const std::string& fill,
               const std::string& stroke, double opacity = 1.0);
  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& stroke,
            double width_px, double opacity = 1.0, const std::string& dash = "");
  /// A circle of `radius` metres.
  void circle(const Eigen::Vector2d& c, double radius, const std::string& fill,
              const std::string& stroke, double stroke_px = 1.0, double opacity = 1.0,
              const std::string& dash = "");
  /// A dot of `radius_px` pixels.
  void dot(const Eigen::Vector2d& c, double radius_px, const std::string& fill,
           double opacity = 1.0);
  /// A cross marker (goal), `size_px` wide.
  void cross(const Eigen::Vector2d& c, double size_px, const std::string& stroke);
  void text(const Eigen::Vector2d& p, const std::string& s, double size_px = 12,
            const std::string& anchor = "start", const std::string& fill = "#222");
  /// Text at pixel coordinates (captions, legends).
  void text_px(double x, double y, const std::string& s, double size_px = 12,
               const std::string& anchor = "start", const std::string& fill = "#222");
  /// A scale bar with a round length (1, 2 or 5 times a power of ten, near a
  /// fifth of the width), bottom left, labelled with format_length.
  void scale_bar();
  /// The scale bar's length in metres.
  double scale_bar_length() const;
  /// Raw SVG elements in pixel coordinates.
  void raw(const std::string& element) { body_ << element << "\n"; }

  std::string str() const;

 private:
  Eigen::AlignedBox2d world_;
  double scale_, margin_, width_, height_, top_ = 0, right_ = 0;
  std::ostringstream body_;
};

std::string escape_xml(const std::string& s);

/// JSON text (nlohmann's dump) made safe to embed in an HTML <script>
/// element: every '<', '>' and '&' (which JSON has only inside strings)
/// becomes \u003c, \u003e, \u0026, so that neither "</script>" nor "<!--"
/// (which would change how the element's end is found) can appear; the value
/// the script parses is the same.
std::string json_for_script(const std::string& json_text);

/// The scale bar's length for a picture `world_width_m` wide: 1, 2 or 5 times
/// a power of ten, at most a fifth of the width.
double round_scale_length(double world_width_m);

/// Estimated width of `s` in a sans-serif font of `size_px` (0.6 em a
/// character, wider than the average of common fonts: layouts that use it leave room).
double text_width_px(const std::string& s, double size_px);
/// `s` broken at spaces into lines no wider than `max_px` (a longer word is cut).
std::vector<std::string> wrap_text(const std::string& s, double size_px, double max_px);

/// One entry of a figure's legend: a line (dashed or not), a dot, a cross or a
/// filled patch in `colour`, then `label`.
struct LegendKey {
  enum class Mark { Line, Dot, Cross, Patch };
  Mark mark = Mark::Line;
  std::string colour, label, dash;
  double width_px = 2;
};

/// A title over a legend, wrapped to the picture's width, in the band above
/// the plot (SvgCanvas's `top_px`): the title's lines, the legend's rows and
/// the plot never overlap, whatever the lengths. The title is drawn in
/// <g id="title">, the legend in <g id="legend"> with a <rect class="legend-box">.
struct FigureHeader {
  std::string title;
  std::vector<LegendKey> keys;
  double title_px = 14, key_px = 11;

  /// The band's height for a picture `width_px` wide with side margins `margin_px`.
  double height(double width_px, double margin_px) const;
  void draw(SvgCanvas& svg) const;
};

/// A legend as a column of keys in <g id="legend"> with a
/// <rect class="legend-box">, its top left corner at (x, y) px; returns the
/// box's width and height. width_of_column() gives the width without drawing.
Eigen::Vector2d draw_legend_column(SvgCanvas& svg, const std::vector<LegendKey>& keys, double x, double y,
                                   double key_px = 11);
double width_of_column(const std::vector<LegendKey>& keys, double key_px = 11);

}  // namespace varm::io
