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
  SvgCanvas(const Eigen::AlignedBox2d& world, double width_px = 800, double margin_px = 40);

  Eigen::Vector2d to_px(const Eigen::Vector2d& p) const;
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
  /// A scale bar with a round length, bottom left.
  void scale_bar();
  /// Raw SVG elements in pixel coordinates.
  void raw(const std::string& element) { body_ << element << "\n"; }

  std::string str() const;

 private:
  Eigen::AlignedBox2d world_;
  double scale_, margin_, width_, height_;
  std::ostringstream body_;
};

std::string escape_xml(const std::string& s);

}  // namespace varm::io
